#pragma once

#include "robot/Kinematics.h"
#include "robot/RobotDescription.h"

#include <array>
#include <string>

namespace zmp::gait {

/// What one step does, fixed when it begins: its timing and how far its swing foot travels.
struct StepPlan {
    double doubleSupportTime = 0.2; ///< s: T_ds, both feet down, the load moving forward
    double singleSupportTime = 2.0; ///< s: T_s, the swing
    double stepLength = 0.07;       ///< m: B, from the support foot to where the swing foot lands
    double stepTime() const { return doubleSupportTime + singleSupportTime; }
};

/// A gait's targets at one instant.
struct GaitTargets {
    robot::JointAngles joints{};   ///< rad, by robot::JointId
    double comX = 0;               ///< m, world: the gait's CoM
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

/// What every gait of the balance loop shares (issue 8): the sequence of steps and the lateral
/// pendulum. Step k is supported by the left foot when k is even (footprint 0 is the left
/// foot, as gait::GaitClock's); it is a double support of T_ds (the load passes to foot k) then
/// a single support of T_s (the other foot swings). A walk of N steps (0: until stop()) starts
/// and ends with the feet side by side; its last ("closing") step lands the swing foot beside
/// the support. The lateral pendulum sits at ±lateralAmplitude on the support foot's side during
/// single support, moves over during double support (a smootherstep) and back to the middle
/// over the closing swing (section II: "alternately positioning the pendulum in its two
/// extreme positions"). What the legs do is the subclass's: beginStep() and legTargets().
/// Drive it forward in time with update(); plans for later steps may change until they begin.
class Gait {
public:
    virtual ~Gait() = default;
    Gait(const Gait&) = delete;
    Gait& operator=(const Gait&) = delete;

    /// The standing posture the walk starts from and returns to, feet side by side.
    virtual const robot::JointAngles& standingPosture() const = 0;
    /// What gait this is, for the operator and the session's events.
    virtual std::string describe() const = 0;
    /// Throws std::invalid_argument, saying why, when this gait cannot walk `plan`.
    virtual void checkPlan(const StepPlan& plan) const;

    /// Starts a walk of `steps` steps (0: until stop()) at time t, from standing with the feet
    /// side by side at world x = `x0`.
    void start(double t, const StepPlan& plan, int steps, double x0 = 0.0);
    /// The plan the next steps take when they begin (parameters edited mid-walk).
    void setPlan(const StepPlan& plan) { nextPlan_ = plan; }
    /// Forgets any walk: standing again with the feet side by side at world x = 0.
    void reset();
    /// The next step to begin is the closing one. No effect once the closing step has begun.
    void stop() { stopRequested_ = true; }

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

protected:
    Gait(const robot::RobotDescription& description, double lateralAmplitude);

    /// Step state().step begins at t (state() is set, the feet stand on their footprints):
    /// returns the world x where its swing foot lands.
    virtual double beginStep(double t) = 0;
    /// The legs' targets at t within the current step (state().timeInStep and doubleSupport
    /// are up to date); the base sets the lateral pendulum's angle afterwards.
    virtual GaitTargets legTargets(double t) = 0;

    /// Where each foot stands (its last footprint), by robot::Side.
    const std::array<double, 2>& footprints() const { return feetX_; }
    /// The plan the next step will take.
    const StepPlan& nextPlan() const { return nextPlan_; }
    /// Where the current step's swing foot left from and lands (world x).
    double swingFrom() const { return swingFrom_; }
    double swingTo() const { return swingTo_; }
    /// The CoM of the last update() (world x): where the walk's first step starts from.
    double lastComX() const { return lastComX_; }
    /// The description's home posture (before any walk, as the robot was switched on).
    const robot::JointAngles& homePosture() const { return home_; }

private:
    void enterStep(double t);
    double lateralAt(double t) const;

    robot::JointAngles home_{};
    double lateralAmplitude_;
    StepState state_;
    StepPlan nextPlan_;
    int stepsWanted_ = 0;
    bool stopRequested_ = false;
    bool stepBegan_ = false;
    bool finished_ = false;
    std::array<double, 2> feetX_{};
    double swingFrom_ = 0;
    double swingTo_ = 0;
    double lateralFrom_ = 0;
    double lateralTo_ = 0;
    double lastT_ = 0;
    double lastComX_ = 0;
};

/// u² u (6u² − 15u + 10) on [0, 1], clamped: starts and ends with zero velocity and acceleration.
double smootherstep(double u);

} // namespace zmp::gait
