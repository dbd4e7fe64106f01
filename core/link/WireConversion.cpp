#include "link/WireConversion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

namespace zmp::link::wire {

namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

std::optional<std::int16_t> checkedAngle(double radians) {
    const double units = radians * ZMP_ANGLE_UNITS_PER_RAD;
    if (!std::isfinite(radians) || std::fabs(units) > kMaxWireAngleUnits) {
        return std::nullopt;
    }
    return static_cast<std::int16_t>(std::lround(units));
}

// Shortest round-trip form, whatever the process's locale (std::to_string follows it).
std::string decimal(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return std::string(text, end);
}

[[noreturn]] void outOfRange(double radians, std::string_view what) {
    throw std::invalid_argument(std::string(what) + " is " + decimal(radians) +
                                " rad, outside the wire range of +-" + decimal(kMaxWireAngleRad) +
                                " rad");
}

// The message is built only when an angle is refused: this runs for every command.
void anglesToWire(const JointAngles& angles, std::int16_t* out, std::string_view what) {
    for (std::size_t j = 0; j < angles.size(); ++j) {
        const auto units = checkedAngle(angles[j]);
        if (!units) {
            outOfRange(angles[j], std::string(what) + " of the " + std::string(kJointNames[j]));
        }
        out[j] = *units;
    }
}

JointAngles anglesFromWire(const std::int16_t* in) {
    JointAngles angles{};
    for (int j = 0; j < kJointCount; ++j) {
        angles[static_cast<std::size_t>(j)] = angleFromWire(in[j]);
    }
    return angles;
}

} // namespace

std::int16_t angleToWire(double radians, std::string_view what) {
    const auto units = checkedAngle(radians);
    if (!units) {
        outOfRange(radians, what);
    }
    return *units;
}

double angleFromWire(std::int16_t units) {
    return static_cast<double>(units) / ZMP_ANGLE_UNITS_PER_RAD;
}

zmp_message toWire(const Message& message, std::uint16_t seq) {
    zmp_message m{};
    m.seq = seq;
    std::visit(Overloaded{
                   [&m](const Hello& h) {
                       m.type = ZMP_MSG_HELLO;
                       m.body.hello.version_major = h.versionMajor;
                       m.body.hello.version_minor = h.versionMinor;
                       m.body.hello.role = static_cast<std::uint8_t>(h.role);
                       m.body.hello.sensor_count = h.sensorCount;
                       m.body.hello.joint_count = h.jointCount;
                       m.body.hello.capabilities =
                           h.reportsServoPositions ? ZMP_CAP_SERVO_POSITIONS : 0;
                       m.body.hello.robot_id = h.robotId;
                       m.body.hello.period_us = h.periodUs;
                       std::copy(h.nonce.begin(), h.nonce.end(), m.body.hello.nonce);
                       std::copy(h.peerNonce.begin(), h.peerNonce.end(), m.body.hello.peer_nonce);
                   },
                   [&m](const Heartbeat& h) {
                       m.type = ZMP_MSG_HEARTBEAT;
                       m.body.heartbeat.time_us = h.timeUs;
                       m.body.heartbeat.echo_seq = h.echoSeq.value_or(0);
                       m.body.heartbeat.flags = h.echoSeq ? ZMP_HEARTBEAT_REPLY : 0;
                   },
                   [&m](const ErrorReport& e) {
                       m.type = ZMP_MSG_ERROR;
                       m.body.error.code = static_cast<std::uint8_t>(e.code);
                       m.body.error.detail = e.detail;
                       m.body.error.ref_seq = e.refSeq;
                       const std::size_t n =
                           std::min<std::size_t>(e.text.size(), ZMP_ERROR_TEXT_MAX);
                       m.body.error.text_len = static_cast<std::uint8_t>(n);
                       std::memcpy(m.body.error.text, e.text.data(), n);
                   },
                   [&m](const SensorFrame& s) {
                       m.type = ZMP_MSG_SENSOR;
                       m.body.sensor.time_us = s.robotTimeUs;
                       m.body.sensor.status =
                           static_cast<std::uint16_t>(s.status & ~ServoPositionsPresent);
                       std::copy(s.forces.begin(), s.forces.end(), m.body.sensor.forces);
                       if (s.servoPositions) {
                           m.body.sensor.status |= ServoPositionsPresent;
                           anglesToWire(*s.servoPositions, m.body.sensor.positions,
                                        "sensor frame: servo position");
                       }
                   },
                   [&m](const JointCommand& c) {
                       m.type = ZMP_MSG_JOINT_COMMAND;
                       m.body.command.answers_seq = c.answersSeq;
                       anglesToWire(c.targets, m.body.command.targets, "joint command: target");
                   },
                   [&m](const Hold& h) {
                       m.type = ZMP_MSG_HOLD;
                       m.body.hold.mode = static_cast<std::uint8_t>(h.mode);
                   },
               },
               message);
    return m;
}

Frame fromWire(const zmp_message& m) {
    Frame frame;
    frame.seq = m.seq;
    frame.tagged = m.tagged != 0;
    switch (m.type) {
    case ZMP_MSG_HELLO: {
        const zmp_hello& h = m.body.hello;
        Hello hello{static_cast<Role>(h.role),
                    h.version_major,
                    h.version_minor,
                    h.sensor_count,
                    h.joint_count,
                    (h.capabilities & ZMP_CAP_SERVO_POSITIONS) != 0,
                    h.robot_id,
                    h.period_us,
                    {},
                    {}};
        std::copy(std::begin(h.nonce), std::end(h.nonce), hello.nonce.begin());
        std::copy(std::begin(h.peer_nonce), std::end(h.peer_nonce), hello.peerNonce.begin());
        frame.message = hello;
        break;
    }
    case ZMP_MSG_HEARTBEAT: {
        Heartbeat h{m.body.heartbeat.time_us, std::nullopt};
        if ((m.body.heartbeat.flags & ZMP_HEARTBEAT_REPLY) != 0) {
            h.echoSeq = m.body.heartbeat.echo_seq;
        }
        frame.message = h;
        break;
    }
    case ZMP_MSG_ERROR:
        frame.message = ErrorReport{static_cast<ErrorCode>(m.body.error.code), m.body.error.detail,
                                    m.body.error.ref_seq,
                                    std::string(m.body.error.text, m.body.error.text_len)};
        break;
    case ZMP_MSG_SENSOR: {
        SensorFrame s;
        s.robotTimeUs = m.body.sensor.time_us;
        s.status = m.body.sensor.status;
        std::copy(std::begin(m.body.sensor.forces), std::end(m.body.sensor.forces),
                  s.forces.begin());
        if ((s.status & ServoPositionsPresent) != 0) {
            s.servoPositions = anglesFromWire(m.body.sensor.positions);
        }
        frame.message = s;
        break;
    }
    case ZMP_MSG_JOINT_COMMAND:
        frame.message =
            JointCommand{m.body.command.answers_seq, anglesFromWire(m.body.command.targets)};
        break;
    case ZMP_MSG_HOLD:
        frame.message = Hold{static_cast<HoldMode>(m.body.hold.mode)};
        break;
    default:
        throw std::logic_error("wire::fromWire: message type " + std::to_string(m.type) +
                               " is not one the decoder accepts");
    }
    return frame;
}

} // namespace zmp::link::wire
