#pragma once
// The protocol's messages as the console and the simulator see them (docs/protocol.md): SI units
// (radians), typed enumerations, optional fields as std::optional. The wire form is the C99
// codec's (firmware/include/zmp_wire.h); WireConversion maps between the two.

#include "robot/Topology.h"

#include <zmp_wire.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace zmp::link {

inline constexpr int kSensorCount =
    ZMP_SENSOR_COUNT; ///< left foot sensors 0..3, then right foot 0..3
inline constexpr int kJointCount = ZMP_JOINT_COUNT;
// The wire's counts (the C codec's) are the robot's shape (robot/Topology.h): one robot, so
// link::JointAngles and robot::JointAngles are one type.
static_assert(ZMP_SENSOR_COUNT == robot::kSensorCount, "the wire carries every force sensor");
static_assert(ZMP_JOINT_COUNT == robot::kJointCount, "the wire carries every joint");

/// The joint order the protocol fixes.
enum class Joint : int {
    LeftHip = ZMP_JOINT_LEFT_HIP,
    LeftKnee = ZMP_JOINT_LEFT_KNEE,
    LeftAnkle = ZMP_JOINT_LEFT_ANKLE,
    RightHip = ZMP_JOINT_RIGHT_HIP,
    RightKnee = ZMP_JOINT_RIGHT_KNEE,
    RightAnkle = ZMP_JOINT_RIGHT_ANKLE,
    LateralPendulum = ZMP_JOINT_LATERAL_PENDULUM,
};

inline constexpr std::array<std::string_view, kJointCount> kJointNames{
    "left hip",   "left knee",   "left ankle",      "right hip",
    "right knee", "right ankle", "lateral pendulum"};

using JointAngles = std::array<double, kJointCount>;       ///< rad, in Joint order
using RawForces = std::array<std::uint16_t, kSensorCount>; ///< ADC counts

/// Largest angle the wire carries, in wire units and in radians: int16 in units of
/// 1 / ZMP_ANGLE_UNITS_PER_RAD rad, symmetric (-32768 is never sent).
inline constexpr int kMaxWireAngleUnits = std::numeric_limits<std::int16_t>::max();
inline constexpr double kMaxWireAngleRad =
    static_cast<double>(kMaxWireAngleUnits) / ZMP_ANGLE_UNITS_PER_RAD;

enum class Role : std::uint8_t { Console = ZMP_ROLE_CONSOLE, Robot = ZMP_ROLE_ROBOT };

/// Bits of SensorFrame::status.
enum StatusBit : std::uint16_t {
    Fallen = ZMP_STATUS_FALLEN,
    ServoFault = ZMP_STATUS_SERVO_FAULT,
    SensorFault = ZMP_STATUS_SENSOR_FAULT,
    HoldActive = ZMP_STATUS_HOLD_ACTIVE,
    ServoPositionsPresent =
        ZMP_STATUS_SERVO_POSITIONS, ///< set by the encoder from SensorFrame::servoPositions
    CommandTimeout = ZMP_STATUS_COMMAND_TIMEOUT, ///< the robot's own watchdog engaged the hold
};

enum class HoldMode : std::uint8_t { Engage = ZMP_HOLD_ENGAGE, Release = ZMP_HOLD_RELEASE };

enum class ErrorCode : std::uint8_t {
    VersionMismatch = ZMP_ERR_VERSION_MISMATCH,
    CountMismatch = ZMP_ERR_COUNT_MISMATCH,
    NotReady = ZMP_ERR_NOT_READY,
    UnknownType = ZMP_ERR_UNKNOWN_TYPE,
    Malformed = ZMP_ERR_MALFORMED,
    OutOfRange = ZMP_ERR_OUT_OF_RANGE,
    ServoFault = ZMP_ERR_SERVO_FAULT,
    SensorFault = ZMP_ERR_SENSOR_FAULT,
    KeyMismatch = ZMP_ERR_KEY_MISMATCH, ///< detail 0: the sender needs a key, 1: it has none
    Other = ZMP_ERR_OTHER,
};

/// A HELLO's session nonce (docs/protocol.md, "Authentication").
using Nonce = std::array<std::uint8_t, ZMP_NONCE_SIZE>;

/// Handshake, both ways.
struct Hello {
    Role role = Role::Console;
    std::uint8_t versionMajor = ZMP_WIRE_VERSION_MAJOR;
    std::uint8_t versionMinor = ZMP_WIRE_VERSION_MINOR;
    std::uint8_t sensorCount = kSensorCount;
    std::uint8_t jointCount = kJointCount;
    bool reportsServoPositions = false;
    std::uint32_t robotId = 0;  ///< robot: its identity; console: the one expected, 0 for any
    std::uint32_t periodUs = 0; ///< robot: its sensor frame period; console: asked, 0 default
    /// The sender's session nonce and (robot) the console's it answers; a keyed encoder fills
    /// them from its authenticator, whatever is here.
    Nonce nonce{};
    Nonce peerNonce{};
};

/// Liveness and round trip, both ways. A reply names the heartbeat it answers.
struct Heartbeat {
    std::uint32_t timeUs = 0; ///< the sender's clock
    std::optional<std::uint16_t> echoSeq;
};

/// Robot to console, once per control period.
struct SensorFrame {
    std::uint32_t robotTimeUs = 0; ///< robot clock at sampling, wraps after 2^32 us
    std::uint16_t status = 0;      ///< StatusBit
    RawForces forces{};
    std::optional<JointAngles> servoPositions; ///< when the board reports them

    [[nodiscard]] bool has(StatusBit bit) const { return (status & bit) != 0; }
};

/// Console to robot: the targets answering one sensor frame.
struct JointCommand {
    std::uint16_t answersSeq = 0; ///< sequence number of the sensor frame answered
    JointAngles targets{};
};

/// Console to robot: stop and hold the posture, or release the hold.
struct Hold {
    HoldMode mode = HoldMode::Engage;
};

/// Both ways.
struct ErrorReport {
    ErrorCode code = ErrorCode::Other;
    std::uint8_t detail = 0;
    std::uint16_t refSeq = 0;
    std::string text; ///< ASCII; the encoder keeps the first 32 characters
};

using Message = std::variant<Hello, Heartbeat, ErrorReport, SensorFrame, JointCommand, Hold>;

/// A message with the sequence number its sender gave it.
struct Frame {
    std::uint16_t seq = 0;
    Message message;
    /// It carried a tag: verified when the receiver has a key (else only a HELLO gets this far,
    /// for the HELLO rules to refuse a keyed peer in words).
    bool tagged = false;
};

} // namespace zmp::link
