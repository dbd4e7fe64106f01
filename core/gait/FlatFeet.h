#pragma once

#include "robot/Kinematics.h"
#include "robot/LegInverseKinematics.h"
#include "robot/RobotDescription.h"

#include <Eigen/Core>

#include <array>
#include <optional>

namespace zmp::gait {

/// Both legs placed by inverse kinematics so that the soles lie flat (parallel to the ground)
/// at given places, the torso upright: what a flat-footed walk asks of the legs.
class FlatFeet {
public:
    explicit FlatFeet(const robot::RobotDescription& description);

    /// Sets the hip, knee and ankle angles of both legs in `q` (the lateral pendulum's is left
    /// alone) so that each sole's centre is at `soles[side]` (x, z) with the hip axis at `hip`
    /// (x, z), in one frame. False when a leg could not reach its sole exactly (out of reach or
    /// beyond a joint's limits; the nearest posture is set then). The sole of `mayPitch`, if
    /// given (a swinging foot), pitches instead where keeping it flat needs its ankle beyond
    /// the ankle's limits: the ankle stops at its limit (as a person's foot points its toe
    /// down after toe-off); `pitch`, if given, gets that sole's pitch (rad, 0 when flat).
    bool place(const Eigen::Vector2d& hip, const std::array<Eigen::Vector2d, 2>& soles,
               robot::JointAngles& q, std::optional<robot::Side> mayPitch = std::nullopt,
               double* pitch = nullptr) const;

    /// place() with the hip at height `hipZ` and its x found so that the posture's CoM (eq. 1,
    /// torso upright) is at `comX`: the CoM moves with the hips (most of the mass is in the
    /// torso and pendulum), so a few fixed-point steps from `hipX` converge (1e-7 m). `hipX`
    /// gets the hip's x.
    bool placeForCom(double comX, double hipZ, double& hipX,
                     const std::array<Eigen::Vector2d, 2>& soles, robot::JointAngles& q,
                     std::optional<robot::Side> mayPitch = std::nullopt,
                     double* pitch = nullptr) const;

private:
    robot::Kinematics kinematics_;
    robot::LegInverseKinematics ik_;
    std::array<robot::JointLimits, 2> ankleLimits_; ///< by robot::Side
};

} // namespace zmp::gait
