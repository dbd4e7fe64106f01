#pragma once
// The robot's side of the wire protocol (docs/protocol.md) on top of a SimulatedRobot: the
// firmware's own rules (firmware/zmp_robot.h: handshake, period, commands within the limits,
// hold, heartbeat replies, the robot's watchdog, the fall report, the error budget) run
// unchanged against a board made of the simulated robot. The simulator adds only what a board
// does not have: the physics, the dropped-link disturbance, the events in words. Byte level
// both ways, so every user (the pseudo-terminal and TCP server, the console's in-process
// transport, the tests) runs the whole protocol path. Driven by one thread; time is the
// simulation's.

#include "sim/SimulatedRobot.h"

#include "link/Authenticator.h"
#include "link/Decoder.h"
#include "link/Messages.h"

#include <zmp_robot.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

namespace zmp::sim {

struct EndpointConfig {
    std::uint32_t robotId = 0x5A4D5031; ///< "ZMP1"; reported in the robot's HELLO
    std::uint32_t periodUs = 10000;     ///< sensor frame period (100 Hz); a console may ask another
    bool reportServoPositions = true;
    /// The robot's watchdog: no valid frame from the console for this long engages the hold.
    double commandTimeoutS = 0.5;
    /// The link's key (docs/protocol.md, "Authentication"): the robot tags every frame and
    /// obeys only authentic ones, and refuses an unkeyed console. None: the bench's link.
    std::optional<link::LinkKey> key;
};

/// What happened on the robot's side, for the operator (zmp-robot-sim prints these).
struct EndpointEvent {
    enum class Kind {
        ConsoleHello,   ///< a console said HELLO and was answered (streaming starts)
        ConsoleRefused, ///< a console of another major version or other counts
        HoldEngaged,    ///< by the console's HOLD
        HoldReleased,
        CommandTimeout, ///< the watchdog engaged the hold
        Fell,
        LinkDropped, ///< the dropped-link disturbance began
        LinkRestored,
        ConsoleError, ///< the console sent an ERROR report
    };
    Kind kind;
    double timeS = 0;
    std::string detail;
};
std::string_view name(EndpointEvent::Kind kind);

/// Counters of the robot's side of the link.
struct EndpointStats {
    std::uint64_t framesSent = 0; ///< that reached the line (not lost to a dropped link)
    std::uint64_t bytesSent = 0;
    std::uint64_t bytesReceived = 0;
    std::uint64_t bytesLostToDrops = 0; ///< both ways, while the link was dropped
    std::uint64_t sensorFrames = 0;
    std::uint64_t commandsApplied = 0;
    std::uint64_t commandsIgnored = 0; ///< under hold, or before the handshake
    std::uint64_t errorsSent = 0;
    std::uint64_t errorsSuppressed = 0; ///< beyond the protocol's 10 reports per second
};

class RobotEndpoint {
public:
    using Output = std::function<void(std::span<const std::uint8_t>)>;
    using EventSink = std::function<void(const EndpointEvent&)>;

    /// `robot` must outlive the endpoint (and the endpoint stays where it is: the firmware's
    /// board points at it). Throws std::invalid_argument when the period is not a whole number
    /// of the robot's physics steps.
    RobotEndpoint(SimulatedRobot& robot, const EndpointConfig& config, Output output = {});
    RobotEndpoint(const RobotEndpoint&) = delete;
    RobotEndpoint& operator=(const RobotEndpoint&) = delete;

    /// Where the robot's bytes go (the line towards the console).
    void setOutput(Output output) { output_ = std::move(output); }
    void setEventSink(EventSink sink) { events_ = std::move(sink); }

    /// The robot's unprompted HELLO (at boot, or when a console opens the line).
    void announce();
    /// Bytes from the console, in order.
    void receive(std::span<const std::uint8_t> bytes);
    /// One control period: the robot advances, the watchdog and the fall test run, and (once a
    /// console said HELLO) a SENSOR frame goes out, sampled at the period's end.
    void runPeriod();

    /// The dropped-link disturbance: every byte either way is lost for `seconds` from now.
    void dropLink(double seconds);
    bool linkDropped() const;

    /// A console completed the handshake and the robot streams.
    bool streaming() const { return zmp_robot_streaming(&state_) != 0; }
    /// Lock-step: the last SENSOR frame is neither answered by its JOINT_COMMAND nor by a HOLD.
    bool awaitingAnswer() const { return zmp_robot_awaiting_answer(&state_) != 0; }
    double periodS() const;
    bool holdActive() const { return zmp_robot_holding(&state_) != 0; }
    EndpointStats stats() const;
    link::DecoderStats decoderStats() const { return link::toDecoderStats(state_.decoder.stats); }
    /// Frames from the console that were not authentic, by reason (keyed robots).
    link::AuthStats authStats() const { return link::toAuthStats(state_.auth.stats); }
    SimulatedRobot& robot() { return robot_; }

private:
    /// The board the firmware's rules drive: the simulated robot.
    static zmp_board boardOf(RobotEndpoint& self);
    void write(std::span<const std::uint8_t> bytes);
    void onEvent(zmp_robot_event event, std::uint32_t value, std::string_view text);
    void notify(EndpointEvent::Kind kind, std::string detail = {});
    double now() const { return robot_.timeS(); }

    SimulatedRobot& robot_;
    Output output_;
    EventSink events_;
    zmp_board board_{};
    zmp_robot state_{};
    EndpointStats stats_; ///< the simulator's own counters (the line, the drops)
    std::string fallCause_;
    double dropUntilS_ = -1;
    bool dropAnnounced_ = false;
};

} // namespace zmp::sim
