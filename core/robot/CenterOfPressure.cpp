#include "robot/CenterOfPressure.h"

namespace zmp::robot {

CenterOfPressure::CenterOfPressure(const RobotDescription& description)
    : thresholdN_(description.sensing.contactThresholdN)
    , hipSpacingM_(description.hipSpacingM) {
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        positionsM_[i] = description.sensors[i].positionM;
    }
}

void CenterOfPressure::estimate(const SensorValues& forcesN, const Eigen::Vector2d& rightFromLeftM,
                                CopReading& reading) const {
    compute(forcesN, rightFromLeftM, std::nullopt, reading);
}

void CenterOfPressure::estimate(const SensorValues& forcesN, const Eigen::Vector2d& rightFromLeftM,
                                Side supportFoot, CopReading& reading) const {
    compute(forcesN, rightFromLeftM, supportFoot, reading);
}

void CenterOfPressure::compute(const SensorValues& forcesN, const Eigen::Vector2d& rightFromLeftM,
                               std::optional<Side> supportFoot, CopReading& reading) const {
    // Per foot: CoP = Σ F_i p_i / Σ F_i over its 4 sensors; the moments are kept for both feet.
    std::array<Eigen::Vector2d, 2> momentN{};
    for (const Side side : {Side::Left, Side::Right}) {
        const std::size_t first = index(side) * kSensorsPerFoot;
        double force = 0;
        Eigen::Vector2d moment = Eigen::Vector2d::Zero();
        for (std::size_t i = first; i < first + kSensorsPerFoot; ++i) {
            force += forcesN[i];
            moment += forcesN[i] * positionsM_[i];
        }
        FootPressure& foot = reading.feet[index(side)];
        foot.forceN = force;
        foot.inContact = force >= thresholdN_;
        foot.copM = foot.inContact ? Eigen::Vector2d(moment / force) : Eigen::Vector2d::Zero();
        momentN[index(side)] = moment;
    }
    const FootPressure& left = reading.feet[index(Side::Left)];
    const FootPressure& right = reading.feet[index(Side::Right)];
    reading.totalForceN = left.forceN + right.forceN;
    reading.lifted = reading.totalForceN < thresholdN_;
    reading.loadedFoot = right.forceN > left.forceN ? Side::Right : Side::Left;
    reading.supportFoot = supportFoot.value_or(reading.loadedFoot);
    reading.contact = left.inContact ? (right.inContact ? Contact::Both : Contact::Left)
                                     : (right.inContact ? Contact::Right : Contact::None);
    if (reading.lifted) {
        reading.copM = Eigen::Vector2d::Zero();
        return;
    }

    // Both feet in the left sole's frame: the right foot's moments shift by F · offset. A foot in
    // the air is left out so that its noise does not pull the CoP, unless neither foot alone
    // reaches the threshold.
    const bool none = reading.contact == Contact::None;
    const bool useLeft = left.inContact || none;
    const bool useRight = right.inContact || none;
    double force = 0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    if (useLeft) {
        force += left.forceN;
        moment += momentN[index(Side::Left)];
    }
    if (useRight) {
        force += right.forceN;
        moment += momentN[index(Side::Right)] + right.forceN * rightFromLeftM;
    }
    const Eigen::Vector2d inLeft = moment / force;
    reading.copM =
        reading.supportFoot == Side::Left ? inLeft : Eigen::Vector2d(inLeft - rightFromLeftM);
}

} // namespace zmp::robot
