#include "robot/LegInverseKinematics.h"

#include <algorithm>
#include <cmath>

namespace zmp::robot {

LegInverseKinematics::LegInverseKinematics(const RobotDescription& description)
    : d_(description) {}

LegSolution LegInverseKinematics::solve(Side side, const Eigen::Vector2d& soleFromHipM,
                                        double torsoPitchRad, double footPitchRad) const {
    const Leg l = leg(side);
    const double thigh = d_.link(l.thigh).lengthM;
    const double shank = d_.link(l.shank).lengthM;

    // The ankle axis sits at (ankle_x, ankle_height) in the sole frame.
    const Eigen::Vector2d ankle =
        soleFromHipM + rotatePitch(footPitchRad, {d_.feet.ankleXM, d_.feet.ankleHeightM});
    const double r = ankle.norm();

    LegSolution solution;
    double cosKnee = (r * r - thigh * thigh - shank * shank) / (2 * thigh * shank);
    if (r > thigh + shank) {
        solution.reach = LegReach::TooFar;
    } else if (r < std::abs(thigh - shank)) {
        solution.reach = LegReach::TooClose;
    }
    cosKnee = std::clamp(cosKnee, -1.0, 1.0);
    const double knee = std::acos(cosKnee); // law of cosines; ≥ 0: the knee bends forward

    // A downward vector r(−sin β, −cos β) has pitch β. The ankle's pitch seen from the hip is the
    // thigh's pitch plus the pitch of the ankle seen along the thigh.
    const double beta = std::atan2(-ankle.x(), -ankle.y());
    const double alongThigh = std::atan2(shank * std::sin(knee), thigh + shank * std::cos(knee));
    const double thighPitch = beta - alongThigh;
    const double shankPitch = thighPitch + knee;

    // A joint's angle is its child's pitch minus its parent's.
    solution.angles = {thighPitch - torsoPitchRad, knee, footPitchRad - shankPitch};

    if (solution.reach == LegReach::Reached) {
        const std::array<std::pair<JointId, double>, 3> joints{{
            {l.hip, solution.angles.hipRad},
            {l.knee, solution.angles.kneeRad},
            {l.ankle, solution.angles.ankleRad},
        }};
        for (const auto& [id, angle] : joints) {
            const JointLimits& limits = d_.joint(id).limits;
            if (angle < limits.minRad || angle > limits.maxRad) {
                solution.reach = LegReach::BeyondLimits;
                solution.limitingJoint = id;
                break;
            }
        }
    }
    return solution;
}

} // namespace zmp::robot
