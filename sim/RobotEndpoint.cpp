#include "sim/RobotEndpoint.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace zmp::sim {

namespace {

constexpr double kNever = -1e300;

std::uint32_t microseconds(double seconds) {
    // The robot's clock wraps after 2^32 µs (docs/protocol.md, SENSOR).
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(seconds * 1e6)));
}

} // namespace

std::string_view name(EndpointEvent::Kind kind) {
    using K = EndpointEvent::Kind;
    switch (kind) {
    case K::ConsoleHello:
        return "console hello";
    case K::ConsoleRefused:
        return "console refused";
    case K::HoldEngaged:
        return "hold engaged";
    case K::HoldReleased:
        return "hold released";
    case K::CommandTimeout:
        return "command timeout";
    case K::Fell:
        return "fell";
    case K::LinkDropped:
        return "link dropped";
    case K::LinkRestored:
        return "link restored";
    case K::ConsoleError:
        return "console error";
    }
    return "event";
}

RobotEndpoint::RobotEndpoint(SimulatedRobot& robot, const EndpointConfig& config, Output output)
    : robot_(robot)
    , config_(config)
    , output_(std::move(output)) {
    errorTimes_.fill(kNever);
    lastOutOfRangeS_.fill(kNever);
    const double steps = config.periodUs * 1e-6 / robot.timestepS();
    if (config.periodUs == 0 || std::fabs(steps - std::round(steps)) > 1e-6) {
        throw std::invalid_argument("the control period (" + std::to_string(config.periodUs) +
                                    " us) is not a whole number of physics steps of " +
                                    std::to_string(robot.timestepS() * 1e3) + " ms");
    }
    stepsPerPeriod_ = std::lround(steps);
}

double RobotEndpoint::periodS() const {
    return static_cast<double>(stepsPerPeriod_) * robot_.timestepS();
}

void RobotEndpoint::setPeriod(std::uint32_t periodUs) {
    // A console may ask for another period; the robot takes it when it is a whole number of
    // physics steps between one step and one second, and says in its HELLO what it runs at.
    const double steps = periodUs * 1e-6 / robot_.timestepS();
    if (periodUs == 0 || periodUs > 1000000 || steps < 1 ||
        std::fabs(steps - std::round(steps)) > 1e-6) {
        return;
    }
    stepsPerPeriod_ = std::lround(steps);
    config_.periodUs = periodUs;
}

std::uint16_t RobotEndpoint::status() const {
    std::uint16_t s = 0;
    if (robot_.fallen()) {
        s |= link::Fallen;
    }
    if (holdActive_) {
        s |= link::HoldActive;
    }
    if (commandTimeout_) {
        s |= link::CommandTimeout;
    }
    return s;
}

bool RobotEndpoint::linkDropped() const {
    // [start, start + length): the frame sampled at the end is through again (the clock adds up
    // time steps, hence the margin).
    return now() < dropUntilS_ - 1e-9;
}

void RobotEndpoint::dropLink(double seconds) {
    dropUntilS_ = now() + seconds;
    dropAnnounced_ = true;
    notify(EndpointEvent::Kind::LinkDropped, std::to_string(std::lround(seconds * 1e3)) + " ms");
}

void RobotEndpoint::notify(EndpointEvent::Kind kind, std::string detail) {
    if (events_) {
        events_(EndpointEvent{kind, now(), std::move(detail)});
    }
}

void RobotEndpoint::send(const link::Message& message) {
    const link::EncodedFrame frame = encoder_.encode(message);
    if (std::holds_alternative<link::SensorFrame>(message)) {
        lastSensorSeq_ = frame.seq;
    }
    if (linkDropped()) {
        stats_.bytesLostToDrops += frame.size;
        return;
    }
    ++stats_.framesSent;
    stats_.bytesSent += frame.size;
    if (output_) {
        output_(frame.bytes());
    }
}

void RobotEndpoint::report(link::ErrorCode code, std::uint8_t detail, std::uint16_t refSeq,
                           std::string text) {
    // errorTimes_ is a ring of the last 10 reports: the oldest must be a second old.
    if (now() - errorTimes_[errorNext_] < 1.0) {
        ++stats_.errorsSuppressed;
        return;
    }
    errorTimes_[errorNext_] = now();
    errorNext_ = (errorNext_ + 1) % errorTimes_.size();
    ++stats_.errorsSent;
    send(link::ErrorReport{code, detail, refSeq, std::move(text)});
}

void RobotEndpoint::announce() {
    link::Hello hello;
    hello.role = link::Role::Robot;
    hello.reportsServoPositions = config_.reportServoPositions;
    hello.robotId = config_.robotId;
    hello.periodUs = config_.periodUs;
    send(hello);
}

void RobotEndpoint::receive(std::span<const std::uint8_t> bytes) {
    stats_.bytesReceived += bytes.size();
    if (linkDropped()) {
        stats_.bytesLostToDrops += bytes.size();
        return;
    }
    decoder_.feed(bytes, [this](const link::Frame& frame) { handle(frame); });
}

void RobotEndpoint::handle(const link::Frame& frame) {
    lastConsoleFrameS_ = now();
    std::visit(
        [this, &frame](const auto& m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, link::Hello>) {
                onHello(m);
            } else if constexpr (std::is_same_v<T, link::JointCommand>) {
                onCommand(frame.seq, m);
            } else if constexpr (std::is_same_v<T, link::Hold>) {
                onHold(m);
            } else if constexpr (std::is_same_v<T, link::Heartbeat>) {
                if (!m.echoSeq) { // a request: answer at once; a reply needs nothing
                    send(link::Heartbeat{microseconds(now()), frame.seq});
                }
            } else if constexpr (std::is_same_v<T, link::ErrorReport>) {
                notify(EndpointEvent::Kind::ConsoleError,
                       "code " + std::to_string(static_cast<int>(m.code)) + ": " + m.text);
            }
            // A SENSOR frame cannot come from a console: ignored.
        },
        frame.message);
}

void RobotEndpoint::onHello(const link::Hello& hello) {
    if (hello.role != link::Role::Console) {
        return; // another robot's HELLO echoed back: not a console
    }
    if (hello.versionMajor != ZMP_WIRE_VERSION_MAJOR) {
        streaming_ = false;
        announce();
        report(link::ErrorCode::VersionMismatch, ZMP_WIRE_VERSION_MAJOR, 0,
               "robot speaks v" + std::to_string(ZMP_WIRE_VERSION_MAJOR));
        notify(EndpointEvent::Kind::ConsoleRefused,
               "protocol major " + std::to_string(hello.versionMajor));
        return;
    }
    if (hello.sensorCount != link::kSensorCount || hello.jointCount != link::kJointCount) {
        streaming_ = false;
        announce();
        const bool sensors = hello.sensorCount != link::kSensorCount;
        report(link::ErrorCode::CountMismatch, sensors ? 0 : 1, 0,
               sensors ? "robot has 8 sensors" : "robot has 7 joints");
        notify(EndpointEvent::Kind::ConsoleRefused, sensors ? "sensor count" : "joint count");
        return;
    }
    setPeriod(hello.periodUs);
    announce();
    streaming_ = true;
    sentSinceAnswer_ = false;
    notify(EndpointEvent::Kind::ConsoleHello, "period " + std::to_string(config_.periodUs) + " us");
}

void RobotEndpoint::onCommand(std::uint16_t seq, const link::JointCommand& command) {
    if (!streaming_) {
        ++stats_.commandsIgnored;
        report(link::ErrorCode::NotReady, 0, seq, "hello first");
        return;
    }
    if (command.answersSeq == lastSensorSeq_) {
        sentSinceAnswer_ = false;
    }
    if (holdActive_) {
        ++stats_.commandsIgnored;
        return;
    }
    ++stats_.commandsApplied;
    const auto clamped = robot_.setTargets(command.targets);
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        if (clamped.test(j) && now() - lastOutOfRangeS_[j] >= 1.0) {
            lastOutOfRangeS_[j] = now();
            report(link::ErrorCode::OutOfRange, static_cast<std::uint8_t>(j), seq,
                   std::string(link::kJointNames[j]) + " target clamped");
        }
    }
}

void RobotEndpoint::onHold(const link::Hold& hold) {
    sentSinceAnswer_ = false;
    if (hold.mode == link::HoldMode::Engage) {
        if (!holdActive_) {
            engageHold(false);
        }
        return;
    }
    if (holdActive_) {
        holdActive_ = false;
        commandTimeout_ = false;
        notify(EndpointEvent::Kind::HoldReleased);
    }
}

void RobotEndpoint::engageHold(bool byWatchdog) {
    holdActive_ = true;
    commandTimeout_ = commandTimeout_ || byWatchdog;
    robot_.holdPosture();
    if (byWatchdog) {
        notify(EndpointEvent::Kind::CommandTimeout,
               "no frame from the console for " +
                   std::to_string(std::lround(config_.commandTimeoutS * 1e3)) + " ms");
    } else {
        notify(EndpointEvent::Kind::HoldEngaged);
    }
}

void RobotEndpoint::runPeriod() {
    robot_.advance(periodS());
    if (dropAnnounced_ && !linkDropped()) {
        dropAnnounced_ = false;
        notify(EndpointEvent::Kind::LinkRestored);
    }
    if (robot_.fallen() && !fallReported_) {
        // docs/protocol.md: on a fall the robot engages the hold and sets FALLEN; the report
        // is an ERROR of code OTHER whose text says why (the protocol has no code for it).
        fallReported_ = true;
        if (!holdActive_) {
            engageHold(false);
        }
        const std::string why = describe(robot_.fallCause());
        notify(EndpointEvent::Kind::Fell, why);
        report(link::ErrorCode::Other, 0, 0, "fell: " + why);
    }
    if (!robot_.fallen()) {
        fallReported_ = false; // the robot was reset
    }
    if (!streaming_) {
        return;
    }
    if (!holdActive_ && now() - lastConsoleFrameS_ >= config_.commandTimeoutS - 1e-9) {
        engageHold(true);
    }
    const RobotReading reading = robot_.read();
    link::SensorFrame frame;
    frame.robotTimeUs = microseconds(reading.timeS);
    frame.status = status();
    frame.forces = reading.forces;
    if (config_.reportServoPositions) {
        frame.servoPositions = reading.positionsRad;
    }
    ++stats_.sensorFrames;
    sentSinceAnswer_ = true;
    send(frame);
}

} // namespace zmp::sim
