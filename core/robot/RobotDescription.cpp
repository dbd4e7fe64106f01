#include "robot/RobotDescription.h"

namespace zmp::robot {

Eigen::Vector3d Link::boxInertia() const {
    // Uniform box about its centre: I_x = m (b² + c²) / 12, and so on.
    const Eigen::Vector3d s2 = sizeM.cwiseProduct(sizeM);
    return massKg / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

double RobotDescription::totalMassKg() const {
    double sum = 0;
    for (const auto& l : links) {
        sum += l.massKg;
    }
    return sum;
}

std::array<double, kJointCount> RobotDescription::homePosture() const {
    std::array<double, kJointCount> q{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
        q[i] = joints[i].homeRad;
    }
    return q;
}

} // namespace zmp::robot
