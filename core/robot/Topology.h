#pragma once
// The paper's robot has a fixed shape (section II): a torso carrying an active lateral pendulum,
// and two legs of thigh, shank and foot; 7 servos (hip, knee, ankle of each leg; the pendulum).
// The description file gives the numbers; this header fixes the names and the tree.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace zmp::robot {

enum class Side : std::size_t { Left = 0, Right = 1 };

enum class LinkId : std::size_t {
    Torso,
    Pendulum,
    LeftThigh,
    LeftShank,
    LeftFoot,
    RightThigh,
    RightShank,
    RightFoot,
};
inline constexpr std::size_t kLinkCount = 8;

enum class JointId : std::size_t {
    LeftHip,
    LeftKnee,
    LeftAnkle,
    RightHip,
    RightKnee,
    RightAnkle,
    Lateral,
};
inline constexpr std::size_t kJointCount = 7;

/// Four force sensors under each foot: channels l0..l3 then r0..r3.
inline constexpr std::size_t kSensorsPerFoot = 4;
inline constexpr std::size_t kSensorCount = 2 * kSensorsPerFoot;

constexpr std::size_t index(Side s) {
    return static_cast<std::size_t>(s);
}
constexpr std::size_t index(LinkId l) {
    return static_cast<std::size_t>(l);
}
constexpr std::size_t index(JointId j) {
    return static_cast<std::size_t>(j);
}

/// The names the description file uses ("left_thigh", "right_ankle", "lateral", "l0", ...).
std::string_view name(Side side);
std::string_view name(LinkId link);
std::string_view name(JointId joint);
std::string_view sensorName(std::size_t sensor);

std::optional<LinkId> linkFromName(std::string_view text);
std::optional<JointId> jointFromName(std::string_view text);
std::optional<std::size_t> sensorFromName(std::string_view text);

/// A leg's links and joints, hip to foot.
struct Leg {
    LinkId thigh;
    LinkId shank;
    LinkId foot;
    JointId hip;
    JointId knee;
    JointId ankle;
};
Leg leg(Side side);

constexpr Side other(Side s) {
    return s == Side::Left ? Side::Right : Side::Left;
}

/// The foot a sensor channel belongs to, and its index under that foot.
constexpr Side sensorSide(std::size_t sensor) {
    return sensor < kSensorsPerFoot ? Side::Left : Side::Right;
}

} // namespace zmp::robot
