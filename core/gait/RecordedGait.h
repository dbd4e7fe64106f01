#pragma once

#include "gait/ComPath.h"
#include "gait/FlatFeet.h"
#include "gait/Gait.h"
#include "gait/GaitCycle.h"
#include "gait/WalkingGait.h"
#include "robot/Kinematics.h"
#include "robot/RobotDescription.h"

#include <Eigen/Core>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace zmp::gait {

/// How the body (the hip axis) moves under a recorded gait.
enum class BodyMotion {
    /// The hip's x puts the CoM on the designed gait's CoM path (gait::ComPath): the pattern's
    /// hips and knees shape the legs, the designed path carries the body (docs/gait.md).
    DesignedCom,
    /// The hip is where the support leg's pattern puts it over the support foot: the pattern's
    /// own body motion, as the paper's robot walked (gait::HumanGait, issue 15).
    Pattern,
};

/// A gait from file (issue 8): a recorded cycle of joint angles (gait::GaitCycle, e.g. a
/// person's), time-scaled to each step's timing and scaled to the robot (docs/gait.md, "Gait
/// from file"):
/// - time: one cycle is two steps; in step k the cycle's phase runs from k/2 to (k+1)/2 over
///   the step's T_ds + T_s, so phase 0 (left heel strike) begins every left-supported step;
/// - amplitude: the pattern is the designed gait's standing posture plus g·(recorded − cycle
///   mean) for the hips and knees, with g chosen (bisection) so that, by the robot's forward
///   kinematics, the left sole is B ahead of the right one at phase 0; the ankles keep both
///   soles flat (the robot's feet have no heel or toe to roll on);
/// - the robot: from the pattern's forward kinematics, the hip's height over the support foot
///   and the other sole's place relative to it; the support foot stays on its footprint; in
///   double support the other one stays on its own; in single support it follows the pattern,
///   corrected (a smootherstep) so that it leaves its footprint and lands on the ground exactly,
///   never below it, its height softly limited to the designed gait's clearance; the hip's x puts
///   the CoM on the designed path (gait::ComPath): the person's CoM motion is a fast, dynamic
///   walk's, which the robot, several times slower, must not keep; the legs by inverse kinematics;
/// - from standing and back: g ramps 0 → s over step 0's swing and back to 0 over the closing
///   step's (and from one step's s to the next's when B changes), never while both feet are down.
class RecordedGait : public Gait {
public:
    /// `design` gives the standing posture (the designed gait's) and the lateral pendulum.
    RecordedGait(const robot::RobotDescription& description, std::shared_ptr<const GaitCycle> cycle,
                 WalkingGaitDesign design = {}, BodyMotion body = BodyMotion::DesignedCom);

    const robot::JointAngles& standingPosture() const override { return standing_; }
    std::string describe() const override;
    /// Refuses a step length no amplitude scale reaches, or one that takes a joint beyond its
    /// limits.
    void checkPlan(const StepPlan& plan) const override;

    /// The amplitude scale whose step at phase 0 is `stepLength` long. Throws
    /// std::invalid_argument, saying why, when there is none.
    double scaleFor(double stepLength) const;
    /// The pattern at `phase` with amplitude scale `gain`: hips and knees as recorded and scaled,
    /// ankles keeping the soles parallel to the ground under an upright torso.
    robot::JointAngles pattern(double phase, double gain) const;
    /// How far the left sole is ahead of the right one in the pattern (torso upright, m).
    double soleDistance(double phase, double gain) const;
    const GaitCycle& cycle() const { return *cycle_; }
    BodyMotion body() const { return body_; }

private:
    double beginStep(double t) override;
    GaitTargets legTargets(double t) override;
    /// Each sole's place (x, z) relative to the hip axis in the pattern, by robot::Side.
    std::array<Eigen::Vector2d, 2> solesFromHip(double phase, double gain) const;
    /// The other sole relative to the support one, in the pattern.
    Eigen::Vector2d otherFromSupport(double phase, double gain) const;
    std::optional<double> findScale(double stepLength, std::string& why) const;
    double phaseAt(double timeInStep) const;
    double gainAt(double timeInStep) const;

    robot::RobotDescription description_;
    robot::Kinematics kinematics_;
    FlatFeet legs_;
    std::shared_ptr<const GaitCycle> cycle_;
    BodyMotion body_;
    double halfFoot_;  ///< m: sole centre to toe (or heel)
    double clearance_; ///< m: the designed gait's swing height, the lowest swing we allow
    robot::JointAngles standing_{};
    ComPath com_;
    mutable std::map<double, double> scales_; ///< by step length: loop thread only
    double gainFrom_ = 0;
    double gainTo_ = 0;
    Eigen::Vector2d liftOff_ = Eigen::Vector2d::Zero(); ///< otherFromSupport() as the foot lifts
    Eigen::Vector2d landing_ = Eigen::Vector2d::Zero(); ///< and as it lands
    double hipOffset_ = 0; ///< m: the hip's height above the pattern's as the step begins
};

} // namespace zmp::gait
