#pragma once
// Planar forward kinematics of the paper's robot: link frames, feet, CoM (eq. 1) and the torso
// angle from the 7 joint angles. Allocation-free; docs/robot-description.md gives the frames.

#include "robot/Planar.h"
#include "robot/RobotDescription.h"

#include <array>

namespace zmp::robot {

/// Joint angles in radians, indexed by JointId.
using JointAngles = std::array<double, kJointCount>;

struct RobotPose {
    /// Each link's frame (origin on its parent joint's axis) and pitch.
    std::array<PlanarPose, kLinkCount> links{};
    /// Each link's centre of mass (x, z).
    std::array<Eigen::Vector2d, kLinkCount> linkComM{};
    /// Each foot's sole frame (centre of the sole at ground level), indexed by Side.
    std::array<PlanarPose, 2> soles{};
    /// The whole robot's centre of mass (x, z), eq. 1.
    Eigen::Vector2d comM = Eigen::Vector2d::Zero();
    /// The torso's pitch in the frame of the pose (positive: leaning forward).
    double torsoPitchRad = 0;
};

class Kinematics {
public:
    explicit Kinematics(const RobotDescription& description);

    /// The pose with the support foot flat on the ground: the result's frame is that foot's sole
    /// frame (x from the foot's centre, z from the ground), the frame X_ZMP is measured in.
    void solve(const JointAngles& q, Side support, RobotPose& pose) const;
    RobotPose solve(const JointAngles& q, Side support) const;

    /// The pose with the torso's frame placed at `torso` (for a floating robot, or a gait
    /// designed from the hips).
    void solveFromTorso(const JointAngles& q, const PlanarPose& torso, RobotPose& pose) const;

    /// The torso's pitch when `support`'s foot stands flat: −(hip + knee + ankle) of that leg.
    static double torsoPitch(const JointAngles& q, Side support);

    double totalMassKg() const { return totalMassKg_; }

private:
    RobotDescription d_;
    double totalMassKg_;
};

/// The LIPM natural frequency ω_n = sqrt(g / z_c), z_c the CoM height in the home posture
/// standing on the left foot (section III: 6.02 rad/s for the paper's robot).
double standingNaturalFrequency(const RobotDescription& description);

} // namespace zmp::robot
