#pragma once

#include "gait/ComPath.h"
#include "gait/FlatFeet.h"
#include "gait/Gait.h"
#include "robot/Kinematics.h"
#include "robot/RobotDescription.h"

#include <array>
#include <string>

namespace zmp::gait {

/// The shape of the designed walk, independent of the reference the controller tracks (the
/// paper compares references on one gait). Timing and step length come per step (StepPlan).
struct WalkingGaitDesign {
    double clearance = 0.015;      ///< m: the swing foot's highest point above the ground
    double lateralAmplitude = 0.5; ///< rad: the pendulum's extreme positions are ±this
    /// Hip height above the ankle's, as a fraction of thigh + shank: the knees stay bent so the
    /// feet can reach B/2 and more ahead of and behind the hips (0.90: ±0.087 m on the paper's
    /// robot, whose home posture, nearly straight-legged, reaches only ±0.03 m).
    double legExtension = 0.90;
};

/// A walk on flat feet in the sagittal plane, designed from a CoM path and swing-foot paths by
/// the legs' inverse kinematics (issue 8; docs/gait.md); the steps and the lateral pendulum as
/// every gait::Gait's:
/// - footprint k (foot k supports step k) lies step length B ahead of footprint k-1; the walk
///   starts and ends with the feet side by side;
/// - in single support the other foot swings on a cycloid, at most `clearance` high, landing B
///   ahead of foot k, or beside it on the closing step;
/// - the CoM on the designed path of gait::ComPath ("human-like");
/// - the torso stays upright.
class WalkingGait : public Gait {
public:
    WalkingGait(const robot::RobotDescription& description, WalkingGaitDesign design);

    /// Knees bent to the walking height, feet side by side, the CoM over the feet' centres,
    /// torso upright.
    const robot::JointAngles& standingPosture() const override { return standing_; }
    std::string describe() const override { return "designed"; }

private:
    double beginStep(double t) override;
    GaitTargets legTargets(double t) override;
    robot::JointAngles solvePosture(double comX, const std::array<double, 2>& soleX,
                                    robot::Side swing, double swingHeight, bool* reached) const;

    FlatFeet legs_;
    WalkingGaitDesign design_;
    robot::JointAngles standing_{};
    double hipHeight_ = 0;
    ComPath com_;
};

} // namespace zmp::gait
