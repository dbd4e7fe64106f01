#pragma once

#include "gait/Quintic.h"
#include "robot/Kinematics.h"
#include "robot/LegInverseKinematics.h"
#include "robot/RobotDescription.h"

#include <array>
#include <optional>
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

/// What one step does, fixed when it begins: its timing and how far its swing foot travels.
struct StepPlan {
    double doubleSupportTime = 0.2; ///< s: T_ds, both feet down, the load moving forward
    double singleSupportTime = 2.0; ///< s: T_s, the swing
    double stepLength = 0.07;       ///< m: B, from the support foot to where the swing foot lands
    double stepTime() const { return doubleSupportTime + singleSupportTime; }
};

/// The designed gait's targets at one instant.
struct GaitTargets {
    robot::JointAngles joints{};   ///< rad, by robot::JointId
    double comX = 0;               ///< m, world: the designed CoM path
    std::array<double, 2> soleX{}; ///< m, world: each sole's centre, by robot::Side
    double swingHeight = 0;        ///< m: the swing foot's height (0 in double support)
    bool ikReached = true;         ///< false if a leg could not reach its target exactly
};

/// Where the walk is.
struct StepState {
    long long step = -1; ///< k, from 0; -1 before the walk
    bool doubleSupport = true;
    robot::Side support = robot::Side::Left;
    double stepStartTime = 0; ///< s
    double timeInStep = 0;    ///< s
    bool closing = false;     ///< the last step: the swing foot lands beside the support
    StepPlan plan;
};

/// A walk on flat feet in the sagittal plane, designed from a CoM path and swing-foot paths by
/// the legs' inverse kinematics (issue 8; docs/gait.md):
/// - footprint k (foot k supports step k) lies step length B ahead of footprint k-1; the first
///   foot is the left one; the walk starts and ends with the feet side by side;
/// - step k: double support T_ds (the load passes to foot k), then single support T_s (the other
///   foot swings on a cycloid, at most `clearance` high, landing B ahead of foot k, or beside it
///   on the closing step);
/// - the CoM moves at B/T0 through the steps, "human-like": it passes midway between the feet at
///   the middle of every double support, as the LIPM references do, and starts and stops at rest
///   on quintic paths (no jump in velocity or acceleration);
/// - the torso stays upright; the lateral pendulum sits at its extreme on the support foot's side
///   during single support and moves over during double support.
/// Drive it forward in time with update(); plans for later steps may change until they begin.
class WalkingGait {
public:
    WalkingGait(const robot::RobotDescription& description, WalkingGaitDesign design);

    /// The standing posture the walk starts from and returns to: knees bent to the walking
    /// height, feet side by side, the CoM over the feet' centres, torso upright.
    const robot::JointAngles& standingPosture() const { return standing_; }

    /// Starts a walk of `steps` steps (0: until stop()) at time t, from standing with the feet
    /// side by side at world x = `x0`.
    void start(double t, const StepPlan& plan, int steps, double x0 = 0.0);
    /// The plan the next steps take when they begin (parameters edited mid-walk).
    void setPlan(const StepPlan& plan) { nextPlan_ = plan; }
    /// Forgets any walk: standing again with the feet side by side at world x = 0.
    void reset();
    /// The next step to begin is the closing one. No effect once the closing step has begun.
    void stop();

    /// Advances to time t (never backwards) and returns the targets there.
    GaitTargets update(double t);
    /// Whether the last update() entered a new step (the loop applies step-boundary parameters).
    bool stepBegan() const { return stepBegan_; }
    /// The closing step is over: the robot stands with its feet side by side.
    bool finished() const { return finished_; }
    bool walking() const { return state_.step >= 0 && !finished_; }
    const StepState& state() const { return state_; }
    /// The world x of the feet when the walk ends (or now, if finished).
    double standingX() const { return feetX_[0]; }

private:
    void beginStep(double t);
    void planCom(double t);
    robot::JointAngles solvePosture(double comX, const std::array<double, 2>& soleX,
                                    robot::Side swing, double swingHeight, bool* reached) const;
    double lateralAt(double t) const;

    robot::RobotDescription description_;
    robot::Kinematics kinematics_;
    robot::LegInverseKinematics ik_;
    WalkingGaitDesign design_;
    robot::JointAngles home_{};
    robot::JointAngles standing_{};
    double hipHeight_ = 0;

    StepState state_;
    StepPlan nextPlan_;
    int stepsWanted_ = 0;
    bool stopRequested_ = false;
    bool stepBegan_ = false;
    bool finished_ = false;
    std::array<double, 2> feetX_{}; ///< where each foot stands (its last footprint)
    double swingFrom_ = 0;
    double swingTo_ = 0;
    Quintic com_;
    double lateralFrom_ = 0;
    double lateralTo_ = 0;
    double lastT_ = 0;
    double lastComX_ = 0;
};

} // namespace zmp::gait
