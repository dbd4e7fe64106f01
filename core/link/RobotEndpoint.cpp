#include "link/RobotEndpoint.h"

#include <variant>

namespace zmp::link {

RobotEndpoint::RobotEndpoint(RobotIdentity identity, Sink sink,
                             std::chrono::microseconds commandTimeout)
    : identity_(identity)
    , sink_(std::move(sink))
    , commandTimeout_(commandTimeout) {}

void RobotEndpoint::receive(std::span<const std::uint8_t> bytes, std::int64_t nowUs) {
    decoder_.feed(bytes, [this, nowUs](const Frame& frame) { handle(frame, nowUs); });
}

void RobotEndpoint::poll(std::int64_t nowUs) {
    if (handshaken_ && lastHeardUs_ && nowUs - *lastHeardUs_ > commandTimeout_.count()) {
        holding_ = true;
        timedOut_ = true;
    }
}

std::optional<std::uint16_t> RobotEndpoint::sendSensorFrame(SensorFrame frame) {
    if (!handshaken_) {
        return std::nullopt;
    }
    frame.status = static_cast<std::uint16_t>(frame.status & ~(HoldActive | CommandTimeout));
    if (holding_) {
        frame.status |= HoldActive;
    }
    if (timedOut_) {
        frame.status |= CommandTimeout;
    }
    if (!identity_.reportsServoPositions) {
        frame.servoPositions.reset();
    }
    const EncodedFrame encoded = encoder_.encode(frame);
    sink_(encoded.bytes());
    return encoded.seq;
}

void RobotEndpoint::announce() {
    sendHello();
}

void RobotEndpoint::sendHello() {
    Hello hello;
    hello.role = Role::Robot;
    hello.reportsServoPositions = identity_.reportsServoPositions;
    hello.robotId = identity_.robotId;
    hello.periodUs = identity_.periodUs;
    write(hello);
}

void RobotEndpoint::write(const Message& message) {
    sink_(encoder_.encode(message).bytes());
}

void RobotEndpoint::sendError(ErrorCode code, std::uint8_t detail, std::uint16_t refSeq,
                              std::int64_t nowUs, std::string text) {
    if (nowUs - errorWindowStartUs_ >= 1000000) {
        errorWindowStartUs_ = nowUs;
        errorsInWindow_ = 0;
    }
    if (errorsInWindow_ >= 10) {
        return;
    }
    ++errorsInWindow_;
    write(ErrorReport{code, detail, refSeq, std::move(text)});
}

void RobotEndpoint::handle(const Frame& frame, std::int64_t nowUs) {
    lastHeardUs_ = nowUs;
    if (const auto* hello = std::get_if<Hello>(&frame.message)) {
        if (hello->role != Role::Console) {
            return;
        }
        sendHello();
        if (hello->versionMajor != ZMP_WIRE_VERSION_MAJOR) {
            handshaken_ = false;
            sendError(ErrorCode::VersionMismatch, ZMP_WIRE_VERSION_MAJOR, frame.seq, nowUs,
                      "robot speaks v1");
            return;
        }
        handshaken_ = true;
        return;
    }
    if (const auto* heartbeat = std::get_if<Heartbeat>(&frame.message)) {
        if (!heartbeat->echoSeq) {
            write(Heartbeat{static_cast<std::uint32_t>(nowUs & 0xFFFFFFFF), frame.seq});
        }
        return;
    }
    if (const auto* hold = std::get_if<Hold>(&frame.message)) {
        holding_ = hold->mode == HoldMode::Engage;
        if (!holding_) {
            timedOut_ = false;
        }
        return;
    }
    if (const auto* command = std::get_if<JointCommand>(&frame.message)) {
        if (!handshaken_) {
            sendError(ErrorCode::NotReady, 0, frame.seq, nowUs, "no HELLO yet");
        } else if (!holding_ && onCommand_) {
            onCommand_(frame.seq, *command);
        }
    }
}

} // namespace zmp::link
