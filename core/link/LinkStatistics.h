#pragma once
// Live link statistics (docs/reliability.md, "Statistics"): what the decoder counted, what was
// sent, how old the last sensor frame is, the round trip and the arrival jitter.

#include "link/Authenticator.h"
#include "link/Decoder.h"
#include "link/PlausibilityWindow.h"

#include <cstdint>
#include <optional>

namespace zmp::link {

/// A snapshot; times in seconds.
struct LinkStatistics {
    DecoderStats received; ///< robot -> console: bytes, frames, CRC failures, gaps ...
    /// CRC-valid frames that could not be the robot's, by reason (the plausibility window).
    PlausibilityStats implausible;
    /// The link is keyed: every frame tagged and checked. False: "not authenticated".
    bool authenticated = false;
    /// CRC-valid frames that were not authentic, by reason (replayed, bad tag ...).
    AuthStats unauthentic;
    std::uint64_t framesSent = 0; ///< console -> robot
    std::uint64_t bytesSent = 0;
    std::uint64_t sendFailures = 0; ///< frames the transport refused (not open, device error)
    std::uint64_t sensorFrames = 0;
    std::optional<double> lastSensorFrameAgeS; ///< since the last valid sensor frame arrived
    std::optional<double> roundTripS;          ///< the last heartbeat's round trip
    std::optional<double> smoothedRoundTripS;  ///< its running average (gain 1/8, RFC 6298)
    double arrivalJitterS = 0; ///< RFC 3550 interarrival jitter of the sensor frames
    std::uint32_t linkLosses = 0;
    std::uint32_t reconnections = 0;
    /// The watchdog came due while the console itself was not running (it fired more than a
    /// period late): the silence was the console's, so it waited one more timeout.
    std::uint32_t consoleStalls = 0;
};

/// Accumulates what the link sees; snapshot() adds the decoder's counters and the ages.
class LinkStatisticsTracker {
public:
    void frameSent(std::size_t bytes);
    void sendFailed();
    /// A valid sensor frame: its arrival on the monotonic clock and its unwrapped robot time.
    void sensorFrame(std::int64_t arrivalNs, std::int64_t robotTimeUs);
    void roundTrip(std::int64_t ns);
    void linkLost();
    void reconnected();
    void consoleStalled();
    /// The robot restarted: its clock is not comparable with the one before.
    void robotRestarted();

    [[nodiscard]] LinkStatistics snapshot(const DecoderStats& received, std::int64_t nowNs) const;

private:
    LinkStatistics totals_;
    std::optional<std::int64_t> lastArrivalNs_;
    std::optional<std::int64_t> lastRobotTimeUs_;
    double jitterNs_ = 0;
};

} // namespace zmp::link
