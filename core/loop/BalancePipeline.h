#pragma once

#include "gait/Gait.h"
#include "gait/Reference.h"
#include "loop/ActiveParameters.h"
#include "robot/CenterOfPressure.h"
#include "robot/ForceCalibration.h"
#include "robot/Kinematics.h"
#include "robot/RobotDescription.h"
#include "session/LoopSample.h"
#include "signal/ButterworthLowPass.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

namespace zmp::control {
class Controller;
class OutputStage;
class SvrController;
} // namespace zmp::control

namespace zmp::loop {

/// One control period's input, as it came off the wire.
struct PeriodInput {
    std::array<std::uint16_t, session::kForceSensorCount> forceCounts{};
    std::optional<robot::JointAngles> servoPositions;
    double robotTime_s = 0;
    std::uint16_t robotStatus = 0;
    std::int64_t arrival_ns = 0;
    std::uint32_t sensorSequence = 0;
};

/// The balance computation of one control period (issue 8), without threads or I/O, so it can
/// be tested and re-run on recorded frames: calibrate and filter the 8 forces, the CoP in the
/// support foot's frame, the gait clock, the reference there, the controller on e and Δe (or on
/// the CoM's error, eq. 1, for the com controller), the
/// correction split between torso and ankle, the joint commands = designed gait + corrections
/// within the joints' limits. Loop thread only.
class BalancePipeline {
public:
    BalancePipeline(const robot::RobotDescription& description, double period_s);
    ~BalancePipeline();

    /// Rebuilds what `changed` parameters (indices of `p`'s model) affect; all when empty.
    /// Throws ParameterError / gait::ParameterError when the combination is refused.
    void configure(const ActiveParameters& p);
    /// The control period from now on (the robot's, from its HELLO). False when it is the one in
    /// force; true when it changed: then what depends on it (the force filter's design, the PD's
    /// derivative filter) is rebuilt by the next configure(), which the caller must make.
    /// Throws std::invalid_argument unless period_s > 0.
    bool setPeriod(double period_s);
    double periodS() const { return period_s_; }
    /// The gait to walk from now on (the designed one, gait::WalkingGait, by default). Taken only
    /// while not walking and when it can walk the current step plan; otherwise throws
    /// std::invalid_argument saying why, and the gait in use stays.
    void setGait(std::unique_ptr<gait::Gait> gait);
    const gait::Gait& gait() const { return *gait_; }
    /// The SVR to use when the controller parameter says "svr" (nullptr: none loaded).
    void setSvr(std::shared_ptr<control::SvrController> svr);

    /// Standing from now on: the commands move from `from` (the posture the robot has) to the
    /// standing posture over `ramp_s`, then hold it; the controller balances the stance.
    void beginStanding(double t, const robot::JointAngles& from, double ramp_s = 1.5);
    /// Whether a walk may start: standing, and the ramp to the standing posture is over.
    bool settled(double t) const { return !standStart_ || t >= *standStart_ + standRamp_s_; }
    /// Whether the period at robot time t begins a new step of the walk (step-boundary parameters
    /// are applied before it, so the step is planned with them).
    bool stepBeginsAt(double t) const;

    /// Starts a walk of `steps` steps (0: until stopWalk()) at robot time t.
    void startWalk(double t, int steps);
    /// The next step will be the last (the feet come together).
    void stopWalk();
    /// Forget filters, controller state and any walk (a new connection).
    void reset();

    /// One period: fills `sample` (all but the loop's own fields: period, state, latency) and
    /// `command`. `walking` says whether the gait advances (walking or stopping).
    void step(const PeriodInput& in, bool walking, session::LoopSample& sample,
              robot::JointAngles& command);

    bool walkFinished() const { return gait_->finished(); }
    /// The walk's current step is its last (the feet come together at its end).
    bool closingStep() const { return gait_->walking() && gait_->state().closing; }
    bool stepBegan() const { return stepBegan_; }
    /// The step plan a walk started now would take.
    gait::StepPlan currentPlan() const { return plan_; }
    const gait::Reference& reference() const { return *reference_; }
    const robot::RobotDescription& description() const { return description_; }
    std::string controllerKind() const;

private:
    void selectController();

    robot::RobotDescription description_;
    double period_s_;
    robot::ForceCalibration calibration_;
    robot::CenterOfPressure cop_;
    robot::Kinematics kinematics_;
    std::unique_ptr<gait::Gait> gait_;
    std::unique_ptr<signal::ButterworthLowPass> filter_;
    double filterCutoff_ = 0;
    std::unique_ptr<gait::Reference> reference_;
    gait::StepPlan plan_;
    std::unique_ptr<control::Controller> ownController_; ///< none, pd or com
    std::shared_ptr<control::SvrController> svr_;
    control::Controller* controller_ = nullptr;
    std::unique_ptr<control::OutputStage> output_;
    bool wantsSvr_ = false;

    bool filterPrimed_ = false;
    std::optional<double> previousError_;
    std::optional<double> previousComError_;
    double comErrorChange_m_ = 0; ///< the CoM error's change, low-passed (kComRateTimeConstant_s)
    double walkStart_ = 0;
    bool stepBegan_ = false;
    robot::JointAngles lastCommand_{};
    std::optional<double> standStart_;
    double standRamp_s_ = 1.5;
    robot::JointAngles standFrom_{};
};

} // namespace zmp::loop
