#pragma once
// Planar inverse kinematics of one leg: the hip, knee and ankle angles that put the foot, at a
// given pitch (flat by default), at a given place relative to the hip. For designing gaits.

#include "robot/Kinematics.h"

#include <optional>

namespace zmp::robot {

struct LegAngles {
    double hipRad = 0;
    double kneeRad = 0;
    double ankleRad = 0;
};

enum class LegReach {
    Reached,
    TooFar,       ///< the ankle is beyond thigh + shank from the hip
    TooClose,     ///< the ankle is nearer the hip than |thigh − shank|
    BeyondLimits, ///< reachable, but only past a joint's limits (`limitingJoint`)
};

struct LegSolution {
    LegReach reach = LegReach::Reached;
    /// The solution when Reached or BeyondLimits; when TooFar or TooClose, the nearest posture
    /// (the leg straight, or folded, pointing at the target).
    LegAngles angles;
    /// The first joint, hip to ankle, whose limits the solution violates.
    std::optional<JointId> limitingJoint;

    bool reached() const { return reach == LegReach::Reached; }
};

class LegInverseKinematics {
public:
    explicit LegInverseKinematics(const RobotDescription& description);

    /// `soleFromHipM`: the sole frame's origin (centre of the sole at ground level) relative to
    /// the hip axis, (x, z) in the frame the torso's pitch is measured in. The knee bends forward
    /// (knee angle ≥ 0), as the paper's human-like gait does.
    LegSolution solve(Side side, const Eigen::Vector2d& soleFromHipM, double torsoPitchRad = 0,
                      double footPitchRad = 0) const;

private:
    const RobotDescription d_;
};

} // namespace zmp::robot
