#pragma once
// The robot's side of the wire protocol (docs/protocol.md) on top of a SimulatedRobot, through
// core/link's face of firmware/'s codec: handshake, one SENSOR frame per control period, joint
// commands to servo targets, hold and release, heartbeat replies, error reports (rate-limited),
// fall reports, and the robot's own command watchdog. Byte level both ways, so every user (the
// pseudo-terminal and TCP server, the console's in-process transport, the tests) runs the whole
// protocol path. Driven by one thread; time is the simulation's.

#include "sim/SimulatedRobot.h"

#include "link/Decoder.h"
#include "link/Encoder.h"
#include "link/Messages.h"

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace zmp::sim {

struct EndpointConfig {
    std::uint32_t robotId = 0x5A4D5031; ///< "ZMP1"; reported in the robot's HELLO
    std::uint32_t periodUs = 10000;     ///< sensor frame period (100 Hz); a console may ask another
    bool reportServoPositions = true;
    /// The robot's watchdog: no valid frame from the console for this long engages the hold.
    double commandTimeoutS = 0.5;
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
    std::uint64_t framesSent = 0;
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

    /// `robot` must outlive the endpoint. Throws std::invalid_argument when the period is not a
    /// whole number of the robot's physics steps.
    RobotEndpoint(SimulatedRobot& robot, const EndpointConfig& config, Output output = {});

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
    bool streaming() const { return streaming_; }
    /// Lock-step: the last SENSOR frame is neither answered by its JOINT_COMMAND nor by a HOLD.
    bool awaitingAnswer() const { return streaming_ && sentSinceAnswer_; }
    double periodS() const;
    bool holdActive() const { return holdActive_; }
    std::uint16_t status() const;
    const EndpointStats& stats() const { return stats_; }
    link::DecoderStats decoderStats() const { return decoder_.stats(); }
    SimulatedRobot& robot() { return robot_; }

private:
    void handle(const link::Frame& frame);
    void onHello(const link::Hello& hello);
    void onCommand(std::uint16_t seq, const link::JointCommand& command);
    void onHold(const link::Hold& hold);
    void engageHold(bool byWatchdog);
    void send(const link::Message& message);
    /// Sends an ERROR if the protocol's budget of 10 reports per second allows.
    void report(link::ErrorCode code, std::uint8_t detail, std::uint16_t refSeq, std::string text);
    void notify(EndpointEvent::Kind kind, std::string detail = {});
    double now() const { return robot_.timeS(); }
    void setPeriod(std::uint32_t periodUs);

    SimulatedRobot& robot_;
    EndpointConfig config_;
    Output output_;
    EventSink events_;
    link::Encoder encoder_;
    link::Decoder decoder_;
    EndpointStats stats_;

    long stepsPerPeriod_ = 1;
    bool streaming_ = false;
    bool holdActive_ = false;
    bool commandTimeout_ = false;
    bool fallReported_ = false;
    bool sentSinceAnswer_ = false;
    std::uint16_t lastSensorSeq_ = 0;
    double lastConsoleFrameS_ = 0;
    double dropUntilS_ = -1;
    bool dropAnnounced_ = false;
    /// Times of the last 10 error reports (a ring): the protocol allows 10 per second.
    std::array<double, 10> errorTimes_{};
    std::size_t errorNext_ = 0;
    std::array<double, robot::kJointCount> lastOutOfRangeS_{};
};

} // namespace zmp::sim
