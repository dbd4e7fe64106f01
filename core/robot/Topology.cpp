#include "robot/Topology.h"

namespace zmp::robot {

namespace {

constexpr std::array<std::string_view, kLinkCount> kLinkNames{
    "torso",     "pendulum",    "left_thigh",  "left_shank",
    "left_foot", "right_thigh", "right_shank", "right_foot",
};
constexpr std::array<std::string_view, kJointCount> kJointNames{
    "left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle", "lateral",
};
constexpr std::array<std::string_view, kSensorCount> kSensorNames{
    "l0", "l1", "l2", "l3", "r0", "r1", "r2", "r3",
};

template <std::size_t N>
std::optional<std::size_t> find(const std::array<std::string_view, N>& names,
                                std::string_view text) {
    for (std::size_t i = 0; i < N; ++i) {
        if (names[i] == text) {
            return i;
        }
    }
    return std::nullopt;
}

} // namespace

std::string_view name(Side side) {
    return side == Side::Left ? "left" : "right";
}
std::string_view name(LinkId link) {
    return kLinkNames.at(index(link));
}
std::string_view name(JointId joint) {
    return kJointNames.at(index(joint));
}
std::string_view sensorName(std::size_t sensor) {
    return kSensorNames.at(sensor);
}

std::optional<LinkId> linkFromName(std::string_view text) {
    const auto i = find(kLinkNames, text);
    return i ? std::optional<LinkId>(static_cast<LinkId>(*i)) : std::nullopt;
}

std::optional<JointId> jointFromName(std::string_view text) {
    const auto i = find(kJointNames, text);
    return i ? std::optional<JointId>(static_cast<JointId>(*i)) : std::nullopt;
}

std::optional<std::size_t> sensorFromName(std::string_view text) {
    return find(kSensorNames, text);
}

Leg leg(Side side) {
    if (side == Side::Left) {
        return {LinkId::LeftThigh, LinkId::LeftShank, LinkId::LeftFoot,
                JointId::LeftHip,  JointId::LeftKnee, JointId::LeftAnkle};
    }
    return {LinkId::RightThigh, LinkId::RightShank, LinkId::RightFoot,
            JointId::RightHip,  JointId::RightKnee, JointId::RightAnkle};
}

} // namespace zmp::robot
