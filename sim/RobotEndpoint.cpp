#include "sim/RobotEndpoint.h"

#include "link/WireConversion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace zmp::sim {

namespace {

RobotEndpoint& self(void* context) {
    return *static_cast<RobotEndpoint*>(context);
}

/// Wire units within the wire's range. The joints' limits lie well inside it, so for a reading
/// this is the converter's saturation, never met in practice.
std::int16_t saturated(double units) {
    return static_cast<std::int16_t>(
        std::clamp<double>(units, -link::kMaxWireAngleUnits, link::kMaxWireAngleUnits));
}

std::int16_t toWireUnits(double radians) {
    // Rounded as the console's encoder rounds: a target at a joint's limit is not clamped.
    return saturated(std::round(radians * ZMP_ANGLE_UNITS_PER_RAD));
}

std::uint32_t stepUs(const SimulatedRobot& robot) {
    return static_cast<std::uint32_t>(std::llround(robot.timestepS() * 1e6));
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
    , output_(std::move(output)) {
    zmp_robot_config c{};
    c.robot_id = config.robotId;
    c.period_us = config.periodUs;
    c.period_step_us = stepUs(robot);
    c.command_timeout_ms = static_cast<std::uint32_t>(std::llround(config.commandTimeoutS * 1e3));
    c.reports_positions = config.reportServoPositions ? 1 : 0;
    if (config.key) {
        c.keyed = 1;
        std::copy(config.key->begin(), config.key->end(), c.key);
    }
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        const robot::JointLimits& limits = robot.description().joints[j].limits;
        c.min_target[j] = toWireUnits(limits.minRad);
        c.max_target[j] = toWireUnits(limits.maxRad);
    }
    board_ = boardOf(*this);
    if (zmp_robot_init(&state_, &c, &board_) != 0) {
        throw std::invalid_argument("the control period (" + std::to_string(config.periodUs) +
                                    " us) is not a whole number of physics steps of " +
                                    std::to_string(robot.timestepS() * 1e3) + " ms");
    }
}

zmp_board RobotEndpoint::boardOf(RobotEndpoint& endpoint) {
    zmp_board b{};
    b.context = &endpoint;
    b.status = [](void* c) -> std::uint16_t {
        return self(c).robot_.fallen() ? ZMP_STATUS_FALLEN : 0;
    };
    b.sample = [](void* c, std::uint16_t forces[ZMP_SENSOR_COUNT],
                  std::int16_t positions[ZMP_JOINT_COUNT]) {
        const RobotReading reading = self(c).robot_.read();
        std::copy(reading.forces.begin(), reading.forces.end(), forces);
        std::transform(reading.positionsRad.begin(), reading.positionsRad.end(), positions,
                       toWireUnits);
    };
    b.set_targets = [](void* c, const std::int16_t targets[ZMP_JOINT_COUNT]) {
        JointVector rad{};
        for (std::size_t j = 0; j < rad.size(); ++j) {
            rad[j] = link::wire::angleFromWire(targets[j]);
        }
        self(c).robot_.setTargets(rad);
    };
    b.hold_posture = [](void* c) {
        self(c).robot_.holdPosture();
    };
    b.uart_write = [](void* c, const std::uint8_t* bytes, std::size_t length) {
        self(c).write({bytes, length});
    };
    b.clock_ms = [](void* c) {
        // The robot's clock is the simulation's (its milliseconds wrap like a board's).
        return static_cast<std::uint32_t>(
            static_cast<std::uint64_t>(std::llround(self(c).now() * 1e3)));
    };
    b.fall_cause = [](void* c) {
        RobotEndpoint& e = self(c);
        e.fallCause_ = describe(e.robot_.fallCause());
        return e.fallCause_.c_str();
    };
    b.random = [](void*, std::uint8_t* bytes, std::size_t length) {
        link::fillRandom({bytes, length});
    };
    b.event = [](void* c, zmp_robot_event event, std::uint32_t value, const char* text,
                 std::size_t length) {
        self(c).onEvent(event, value, text != nullptr ? std::string_view(text, length) : "");
    };
    return b;
}

double RobotEndpoint::periodS() const {
    return zmp_robot_period_us(&state_) * 1e-6;
}

EndpointStats RobotEndpoint::stats() const {
    const zmp_robot_stats& r = state_.stats;
    EndpointStats s = stats_;
    s.sensorFrames = r.sensor_frames;
    s.commandsApplied = r.commands_applied;
    s.commandsIgnored = r.commands_ignored;
    s.errorsSent = r.errors_sent;
    s.errorsSuppressed = r.errors_suppressed;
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

void RobotEndpoint::onEvent(zmp_robot_event event, std::uint32_t value, std::string_view text) {
    using K = EndpointEvent::Kind;
    switch (event) {
    case ZMP_EVENT_CONSOLE_HELLO:
        notify(K::ConsoleHello, "period " + std::to_string(value) + " us");
        return;
    case ZMP_EVENT_REFUSED_VERSION:
        notify(K::ConsoleRefused, "protocol major " + std::to_string(value));
        return;
    case ZMP_EVENT_REFUSED_COUNTS:
        notify(K::ConsoleRefused, value == 0 ? "sensor count" : "joint count");
        return;
    case ZMP_EVENT_REFUSED_KEY:
        notify(K::ConsoleRefused, value == 0 ? "the console has no key; this robot needs one"
                                             : "the console has a key; this robot has none");
        return;
    case ZMP_EVENT_HOLD_ENGAGED:
        notify(K::HoldEngaged);
        return;
    case ZMP_EVENT_HOLD_RELEASED:
        notify(K::HoldReleased);
        return;
    case ZMP_EVENT_COMMAND_TIMEOUT:
        notify(K::CommandTimeout, "no frame from the console for " + std::to_string(value) + " ms");
        return;
    case ZMP_EVENT_FELL:
        notify(K::Fell, std::string(text));
        return;
    case ZMP_EVENT_CONSOLE_ERROR:
        notify(K::ConsoleError, "code " + std::to_string(value) + ": " + std::string(text));
        return;
    }
}

void RobotEndpoint::write(std::span<const std::uint8_t> bytes) {
    if (linkDropped()) {
        stats_.bytesLostToDrops += bytes.size();
        return;
    }
    ++stats_.framesSent;
    stats_.bytesSent += bytes.size();
    if (output_) {
        output_(bytes);
    }
}

void RobotEndpoint::announce() {
    zmp_robot_announce(&state_);
}

void RobotEndpoint::receive(std::span<const std::uint8_t> bytes) {
    stats_.bytesReceived += bytes.size();
    if (linkDropped()) {
        stats_.bytesLostToDrops += bytes.size();
        return;
    }
    zmp_robot_receive(&state_, bytes.data(), bytes.size());
}

void RobotEndpoint::runPeriod() {
    robot_.advance(periodS());
    if (dropAnnounced_ && !linkDropped()) {
        dropAnnounced_ = false;
        notify(EndpointEvent::Kind::LinkRestored);
    }
    zmp_robot_period(&state_);
}

} // namespace zmp::sim
