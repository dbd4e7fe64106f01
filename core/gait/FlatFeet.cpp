#include "gait/FlatFeet.h"

#include <algorithm>
#include <cmath>

namespace zmp::gait {

FlatFeet::FlatFeet(const robot::RobotDescription& description)
    : kinematics_(description)
    , ik_(description)
    , ankleLimits_{description.joint(robot::leg(robot::Side::Left).ankle).limits,
                   description.joint(robot::leg(robot::Side::Right).ankle).limits} {}

bool FlatFeet::place(const Eigen::Vector2d& hip, const std::array<Eigen::Vector2d, 2>& soles,
                     robot::JointAngles& q, std::optional<robot::Side> mayPitch,
                     double* pitch) const {
    bool reached = true;
    for (robot::Side side : {robot::Side::Left, robot::Side::Right}) {
        const robot::Leg joints = robot::leg(side);
        const Eigen::Vector2d target = soles[robot::index(side)] - hip;
        robot::LegSolution leg = ik_.solve(side, target);
        if (mayPitch == side) {
            // Pitch the sole by what the ankle lacks; the shank's pitch changes a little with
            // it, so a few rounds bring the ankle onto its limit.
            constexpr double kInside = 1e-6; // rad: land inside the limit, not on it
            const robot::JointLimits& limits = ankleLimits_[robot::index(side)];
            double footPitch = 0;
            for (int round = 0; round < 6 && leg.reach == robot::LegReach::BeyondLimits &&
                                leg.limitingJoint == joints.ankle;
                 ++round) {
                const double ankle = leg.angles.ankleRad;
                footPitch +=
                    std::clamp(ankle, limits.minRad + kInside, limits.maxRad - kInside) - ankle;
                leg = ik_.solve(side, target, 0.0, footPitch);
            }
            if (pitch) {
                *pitch = footPitch;
            }
        }
        reached = reached && leg.reached();
        q[robot::index(joints.hip)] = leg.angles.hipRad;
        q[robot::index(joints.knee)] = leg.angles.kneeRad;
        q[robot::index(joints.ankle)] = leg.angles.ankleRad;
    }
    return reached;
}

bool FlatFeet::placeForCom(double comX, double hipZ, double& hipX,
                           const std::array<Eigen::Vector2d, 2>& soles, robot::JointAngles& q,
                           std::optional<robot::Side> mayPitch, double* pitch) const {
    robot::RobotPose pose;
    bool reached = true;
    for (int iteration = 0; iteration < 6; ++iteration) {
        reached = place({hipX, hipZ}, soles, q, mayPitch, pitch);
        kinematics_.solveFromTorso(q, robot::PlanarPose{{hipX, hipZ}, 0.0}, pose);
        const double error = comX - pose.comM.x();
        hipX += error;
        if (std::abs(error) < 1e-7) {
            break;
        }
    }
    return reached;
}

} // namespace zmp::gait
