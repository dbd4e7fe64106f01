#pragma once
// The robot's side of the protocol's rules (docs/protocol.md, "Handshake", "Timing", "Receiving"):
// answering HELLO and heartbeats, the hold, the robot's own watchdog, error reports. Plain C++
// with an injected clock and byte sink, for the simulator and for the tests' far ends; a board
// implements the same rules over firmware/'s codec.

#include "link/Decoder.h"
#include "link/Encoder.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>

namespace zmp::link {

struct RobotIdentity {
    std::uint32_t robotId = 1;
    std::uint32_t periodUs = 10000;
    bool reportsServoPositions = true;
};

class RobotEndpoint {
public:
    using Sink = std::function<void(std::span<const std::uint8_t>)>;
    using CommandHandler = std::function<void(std::uint16_t seq, const JointCommand&)>;

    RobotEndpoint(RobotIdentity identity, Sink sink,
                  std::chrono::microseconds commandTimeout = std::chrono::milliseconds(500));

    /// Bytes from the console, at robot time `nowUs`.
    void receive(std::span<const std::uint8_t> bytes, std::int64_t nowUs);
    /// Checks the robot's watchdog at `nowUs`: no frame from the console for the command
    /// timeout engages the hold (HOLD_ACTIVE and COMMAND_TIMEOUT).
    void poll(std::int64_t nowUs);
    /// Sends one sensor frame with the hold bits set as the endpoint knows them, if the console
    /// has said HELLO; its sequence number, or nothing.
    std::optional<std::uint16_t> sendSensorFrame(SensorFrame frame);
    /// Sends HELLO unprompted (a robot announcing itself at boot).
    void announce();
    /// A fall (or anything else the robot decides): engages the hold.
    void engageHold() { holding_ = true; }

    /// Called for each joint command accepted (not while holding).
    void onCommand(CommandHandler handler) { onCommand_ = std::move(handler); }

    [[nodiscard]] bool handshaken() const { return handshaken_; }
    [[nodiscard]] bool holding() const { return holding_; }
    [[nodiscard]] bool commandTimedOut() const { return timedOut_; }
    [[nodiscard]] DecoderStats stats() const { return decoder_.stats(); }

private:
    void handle(const Frame& frame, std::int64_t nowUs);
    void sendError(ErrorCode code, std::uint8_t detail, std::uint16_t refSeq, std::int64_t nowUs,
                   std::string text);
    void write(const Message& message);
    void sendHello();

    RobotIdentity identity_;
    Sink sink_;
    std::chrono::microseconds commandTimeout_;
    Encoder encoder_;
    Decoder decoder_;
    CommandHandler onCommand_;
    bool handshaken_ = false;
    bool holding_ = false;
    bool timedOut_ = false;
    std::optional<std::int64_t> lastHeardUs_;
    /// Error reports: at most 10 a second (docs/protocol.md).
    std::int64_t errorWindowStartUs_ = 0;
    int errorsInWindow_ = 0;
};

} // namespace zmp::link
