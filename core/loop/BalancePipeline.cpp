#include "loop/BalancePipeline.h"

#include "control/ComStateController.h"
#include "control/Controller.h"
#include "control/OutputStage.h"
#include "control/PdController.h"
#include "control/SvrController.h"
#include "gait/WalkingGait.h"
#include "link/Messages.h"
#include "loop/BalanceParameters.h"
#include "loop/ReferencePlan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace zmp::loop {

namespace {

using robot::JointId;
using robot::Side;

constexpr double kWireAngleLimit_rad = link::kMaxWireAngleRad; // the wire carries no more
/// The low-pass of the CoM error's change: 45 ms, 0.8 of the last change kept per 10 ms period,
/// the time constant the CoM-state PD's gains were tuned with on the twin (docs/controller.md).
/// The pipeline filters, not the controller, so that the change the com controller acts on is
/// the one recorded (delta_com_error_m) and the one an SVR trained on its walks reads: the raw
/// change carries the servos' position noise (0.7° a period through K_v), which an SVR of it
/// passed on to the joints.
constexpr double kComRateTimeConstant_s = 0.045;

} // namespace

BalancePipeline::BalancePipeline(const robot::RobotDescription& description, double period_s)
    : description_(description)
    , period_s_(period_s)
    , calibration_(description)
    , cop_(description)
    , kinematics_(description)
    , gait_(std::make_unique<gait::WalkingGait>(description, gait::WalkingGaitDesign{})) {
    if (!(period_s > 0)) {
        throw std::invalid_argument("BalancePipeline: the control period must be > 0");
    }
    lastCommand_ = gait_->standingPosture();
}

BalancePipeline::~BalancePipeline() = default;

bool BalancePipeline::setPeriod(double period_s) {
    if (!(period_s > 0)) {
        throw std::invalid_argument("BalancePipeline: the control period must be > 0");
    }
    if (period_s == period_s_) {
        return false;
    }
    period_s_ = period_s;
    filter_.reset();        // designed for 1 / period_s_ (eq. 11's filter)
    ownController_.reset(); // its derivative filter's time constant is in periods
    controller_ = nullptr;
    return true;
}

void BalancePipeline::configure(const ActiveParameters& p) {
    // Reference: eqs. 2, 4-5, 7-8 with this walk's timing and the robot's half foot length.
    const gait::StepPlan plan = stepPlan(p.model(), p.values());
    gait_->checkPlan(plan); // e.g. a step length the gait from file cannot reach
    plan_ = plan;
    const gait::ReferenceParameters r = referenceParameters(p.model(), p.values(), description_);
    reference_ = std::make_unique<gait::Reference>(r, gait::Side::Left);
    gait_->setPlan(plan_);

    const double cutoff = p.value(param::kFilterCutoff);
    if (!filter_ || cutoff != filterCutoff_) {
        filter_ = std::make_unique<signal::ButterworthLowPass>(
            description_.sensing.filterOrder, cutoff, 1.0 / period_s_, session::kForceSensorCount);
        filterCutoff_ = cutoff;
        filterPrimed_ = false;
    }

    const std::string& controller = p.choice(param::kController);
    wantsSvr_ = controller == "svr";
    control::PdGains gains;
    gains.kp_rad_per_m = p.value(param::kKp);
    gains.kd_rad_s_per_m = p.value(param::kKd);
    gains.derivativeTimeConstant_s = 2 * period_s_; // tames the sensors' vibration on Δe
    control::ComStateGains comGains;
    comGains.kc_rad_per_m = p.value(param::kKc);
    comGains.kv_rad_s_per_m = p.value(param::kKv);
    comGains.derivativeTimeConstant_s = 0.0; // its input is low-passed already (above)
    if (controller == "pd") {
        auto* pd = dynamic_cast<control::PdController*>(ownController_.get());
        if (!pd || pd->gains().kp_rad_per_m != gains.kp_rad_per_m ||
            pd->gains().kd_rad_s_per_m != gains.kd_rad_s_per_m) {
            ownController_ = std::make_unique<control::PdController>(gains);
        }
    } else if (controller == "com") {
        auto* com = dynamic_cast<control::ComStateController*>(ownController_.get());
        if (!com || com->gains().kc_rad_per_m != comGains.kc_rad_per_m ||
            com->gains().kv_rad_s_per_m != comGains.kv_rad_s_per_m) {
            ownController_ = std::make_unique<control::ComStateController>(comGains);
        }
    } else if (!dynamic_cast<control::NoController*>(ownController_.get())) {
        ownController_ = std::make_unique<control::NoController>();
    }
    selectController();

    if (!output_) {
        control::OutputStageConfig config;
        config.maxCorrection_rad = 0.35; // ±20°: beyond it the robot is falling, not balancing
        config.maxRate_rad_per_s = 2.0;  // within the servos' 5 rad/s, with room for the gait
        config.split.torsoFraction = description_.controlSplit.torsoShare;
        config.split.ankleFraction = description_.controlSplit.ankleShare;
        config.split.ankleDivisor = description_.controlSplit.ankleDivisor;
        output_ = std::make_unique<control::OutputStage>(config);
    }
}

void BalancePipeline::setGait(std::unique_ptr<gait::Gait> gait) {
    if (!gait) {
        throw std::invalid_argument("no gait given");
    }
    if (gait_->walking()) {
        throw std::invalid_argument("the robot is walking: a gait is changed only between walks");
    }
    gait->checkPlan(plan_);
    gait->setPlan(plan_);
    gait_ = std::move(gait);
}

void BalancePipeline::setSvr(std::shared_ptr<control::SvrController> svr) {
    svr_ = std::move(svr);
    selectController();
}

void BalancePipeline::selectController() {
    // "svr" with no model loaded runs without control (the loop says so in an event).
    controller_ =
        wantsSvr_ && svr_ ? static_cast<control::Controller*>(svr_.get()) : ownController_.get();
}

std::string BalancePipeline::controllerKind() const {
    return controller_ ? std::string(controller_->kind()) : std::string("none");
}

void BalancePipeline::beginStanding(double t, const robot::JointAngles& from, double ramp_s) {
    standStart_ = t;
    standRamp_s_ = ramp_s;
    standFrom_ = from;
}

bool BalancePipeline::stepBeginsAt(double t) const {
    if (!gait_->walking()) {
        return false;
    }
    const auto& state = gait_->state();
    return !state.closing && t - walkStart_ >= state.stepStartTime + state.plan.stepTime();
}

void BalancePipeline::startWalk(double t, int steps) {
    standStart_.reset();
    walkStart_ = t;
    gait_->start(0.0, plan_, steps, gait_->standingX());
    previousError_.reset();
    previousComError_.reset();
    comErrorChange_m_ = 0.0;
    if (controller_) {
        controller_->reset();
    }
    output_->reset();
}

void BalancePipeline::stopWalk() {
    gait_->stop();
}

void BalancePipeline::reset() {
    filterPrimed_ = false;
    previousError_.reset();
    previousComError_.reset();
    comErrorChange_m_ = 0.0;
    if (controller_) {
        controller_->reset();
    }
    if (output_) {
        output_->reset();
    }
    gait_->reset();
    standStart_.reset();
    lastCommand_ = gait_->standingPosture();
}

void BalancePipeline::step(const PeriodInput& in, bool walking, session::LoopSample& s,
                           robot::JointAngles& command) {
    s.sensorSequence = in.sensorSequence;
    s.robotTime_s = in.robotTime_s;
    s.arrival_ns = in.arrival_ns;
    s.robotStatus = in.robotStatus;
    // The raw inputs as received, for the recording (a re-run feeds them back).
    std::copy(in.forceCounts.begin(), in.forceCounts.end(), s.forceCounts.begin());
    s.servoReported = in.servoPositions.has_value();

    // Sensing: counts -> N, then the Butterworth low-pass (section V), primed with the first
    // reading so a loaded sensor does not start from a transient.
    robot::SensorValues counts;
    robot::SensorValues newtons;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        counts[i] = in.forceCounts[i];
    }
    calibration_.toNewtons(counts, newtons);
    if (!filterPrimed_) {
        filter_->reset(newtons);
        filterPrimed_ = true;
    }
    filter_->process(newtons, newtons);
    std::copy(newtons.begin(), newtons.end(), s.force_N.begin());

    // The gait: where the feet are, which one supports, the designed joint angles.
    gait::GaitTargets targets;
    const gait::StepState* step = nullptr;
    stepBegan_ = false;
    if (walking && !gait_->finished()) {
        targets = gait_->update(in.robotTime_s - walkStart_);
        stepBegan_ = gait_->stepBegan();
        step = &gait_->state();
        s.gaitTime_s = in.robotTime_s - walkStart_;
    } else {
        targets = gait_->update(0.0); // standing: the walk's end posture, or the start one
        targets.joints = gait_->finished() ? targets.joints : gait_->standingPosture();
        if (standStart_) {
            // Ease from where the robot was into the standing posture (no jump for the servos).
            const double u = std::clamp((in.robotTime_s - *standStart_) / standRamp_s_, 0.0, 1.0);
            const double w = u * u * (3 - 2 * u);
            for (std::size_t j = 0; j < targets.joints.size(); ++j) {
                targets.joints[j] = standFrom_[j] + w * (targets.joints[j] - standFrom_[j]);
            }
        }
        s.gaitTime_s = 0;
    }
    const Side support = step ? step->support : Side::Left;
    s.step = step ? static_cast<int>(step->step) : 0;
    s.phase = !step || step->doubleSupport ? session::SupportPhase::Double
                                           : session::SupportPhase::Single;
    s.supportFoot = support == Side::Left ? session::Foot::Left : session::Foot::Right;

    // CoP in the support foot's frame (section V); the feet's relative place from the gait.
    const Eigen::Vector2d rightFromLeft(targets.soleX[robot::index(Side::Right)] -
                                            targets.soleX[robot::index(Side::Left)],
                                        -description_.hipSpacingM);
    robot::CopReading cop;
    cop_.estimate(newtons, rightFromLeft, support, cop);
    s.forceLeft_N = cop.feet[robot::index(Side::Left)].forceN;
    s.forceRight_N = cop.feet[robot::index(Side::Right)].forceN;
    s.xZmp_m = cop.copM.x();

    // The reference in the support foot's frame. It depends only on the time into the step
    // (x(t + T0) = x(t) + B, and footprints are B apart), so any step's start will do: step 1's
    // keeps t away from the walk's start. Standing: the ZMP over the feet's centre.
    if (step) {
        const double t = reference_->clock().stepStart(1) + step->timeInStep;
        const auto point = reference_->at(t);
        s.xZmpRef_m = point.foot.zmp;
        s.xComRef_m = point.foot.com;
    } else {
        s.xZmpRef_m = 0;
        s.xComRef_m = 0;
    }

    // The controller on e and Δe (section V), or on the CoM's error (the com controller), then
    // saturation, rate limit and the split. The CoM (eq. 1) from the angles as the servos
    // reported them, else as last commanded; in the support foot's frame, as x_com_ref is.
    s.error_m = s.xZmp_m - s.xZmpRef_m;
    s.deltaError_m = previousError_ ? s.error_m - *previousError_ : 0.0;
    previousError_ = s.error_m;
    const robot::JointAngles& measured = in.servoPositions ? *in.servoPositions : lastCommand_;
    s.comError_m = kinematics_.solve(measured, support).comM.x() - s.xComRef_m;
    // Its change, low-passed: exactly the first-order filter's response to a change that is
    // linear within each period (as PdController discretises its derivative), so that K_v times
    // this over the period is the CoM-state PD's filtered rate term.
    const double comStep = previousComError_ ? s.comError_m - *previousComError_ : 0.0;
    previousComError_ = s.comError_m;
    const double keep = std::exp(-period_s_ / kComRateTimeConstant_s);
    comErrorChange_m_ = keep * comErrorChange_m_ + (1.0 - keep) * comStep;
    s.deltaComError_m = comErrorChange_m_;
    double correction = 0;
    if (!cop.lifted && controller_) {
        correction = controller_->correction(
            {s.error_m, s.deltaError_m, period_s_, s.comError_m, s.deltaComError_m});
    }
    const control::JointCorrection split = output_->apply(correction, period_s_, 0.0, 0.0);
    s.correction_rad = split.correction_rad;
    s.torsoCorrection_rad = split.torso_rad;
    s.ankleCorrection_rad = split.ankle_rad;

    // Commands = designed gait + corrections. A positive correction leans the robot back (both
    // hips and both ankles open), which moves the ZMP back: c = +K e (docs/gait.md).
    command = targets.joints;
    for (Side side : {Side::Left, Side::Right}) {
        const robot::Leg leg = robot::leg(side);
        command[robot::index(leg.hip)] += split.torso_rad;
        command[robot::index(leg.ankle)] += split.ankle_rad;
    }
    for (std::size_t j = 0; j < command.size(); ++j) {
        const auto& limits = description_.joints[j].limits;
        command[j] = std::clamp(command[j], std::max(limits.minRad, -kWireAngleLimit_rad),
                                std::min(limits.maxRad, kWireAngleLimit_rad));
    }
    lastCommand_ = command;

    // What the robot's angles are: measured when the servos report, else as commanded.
    const robot::JointAngles& q = in.servoPositions ? *in.servoPositions : command;
    std::copy(command.begin(), command.end(), s.jointCommand_rad.begin());
    std::copy(q.begin(), q.end(), s.jointMeasured_rad.begin());
    s.thetaTorso_rad = robot::Kinematics::torsoPitch(q, support);
    s.thetaAnkle_rad = q[robot::index(robot::leg(support).ankle)];
    s.thetaLateral_rad = q[robot::index(JointId::Lateral)];
}

} // namespace zmp::loop
