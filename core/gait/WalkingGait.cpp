#include "gait/WalkingGait.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace zmp::gait {

namespace {

using robot::JointId;
using robot::Side;

constexpr double kPi = std::numbers::pi;

double smootherstep(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (u * (6 * u - 15) + 10);
}

Side supportOf(long long step) {
    return step % 2 == 0 ? Side::Left : Side::Right;
}

} // namespace

WalkingGait::WalkingGait(const robot::RobotDescription& description, WalkingGaitDesign design)
    : description_(description)
    , kinematics_(description)
    , ik_(description)
    , design_(design)
    , home_(description.homePosture()) {
    const auto& left = robot::leg(Side::Left);
    const double legLength =
        description.link(left.thigh).lengthM + description.link(left.shank).lengthM;
    hipHeight_ = description.feet.ankleHeightM + design_.legExtension * legLength;
    bool reached = false;
    standing_ = solvePosture(0.0, {0.0, 0.0}, Side::Right, 0.0, &reached);
    if (!reached) {
        throw std::invalid_argument("WalkingGait: the standing posture is out of the legs' reach");
    }
}

void WalkingGait::start(double t, const StepPlan& plan, int steps, double x0) {
    feetX_ = {x0, x0};
    nextPlan_ = plan;
    stepsWanted_ = std::max(steps, 0);
    stopRequested_ = false;
    finished_ = false;
    state_ = StepState{};
    lastT_ = t;
    lastComX_ = x0;
    lateralTo_ = 0;
    beginStep(t);
    stepBegan_ = true;
}

void WalkingGait::stop() {
    stopRequested_ = true;
}

void WalkingGait::reset() {
    state_ = StepState{};
    feetX_ = {0.0, 0.0};
    stopRequested_ = false;
    stepBegan_ = false;
    finished_ = false;
    lastT_ = 0;
    lastComX_ = 0;
    lateralTo_ = 0;
}

void WalkingGait::beginStep(double t) {
    const long long k = state_.step + 1;
    const StepPlan plan = nextPlan_;
    const bool closing = stopRequested_ || (stepsWanted_ > 0 && k >= stepsWanted_ - 1);
    const Side support = supportOf(k);
    const Side swing = robot::other(support);
    swingFrom_ = feetX_[robot::index(swing)];
    swingTo_ =
        closing ? feetX_[robot::index(support)] : feetX_[robot::index(support)] + plan.stepLength;
    state_ = StepState{k, true, support, t, 0.0, closing, plan};
    lateralFrom_ = lateralTo_;
    lateralTo_ = support == Side::Left ? design_.lateralAmplitude : -design_.lateralAmplitude;
    planCom(t);
}

void WalkingGait::planCom(double t) {
    const Quintic::State now = state_.step == 0 ? Quintic::State{lastComX_, 0.0, 0.0} : com_.at(t);
    const StepPlan& p = state_.plan;
    const double end = t + p.stepTime();
    const double supportX = feetX_[robot::index(state_.support)];
    if (state_.closing) {
        // Come to rest over the feet, side by side, when the closing step ends.
        com_ = Quintic(t, now, end, {supportX, 0.0, 0.0});
        return;
    }
    // Next step: the CoM passes midway between the feet at the middle of its double support,
    // moving at B/T0 (what the LIPM references do at steady speed).
    const double speed = nextPlan_.stepLength / nextPlan_.stepTime();
    const double midway = 0.5 * (supportX + swingTo_);
    const double atNextStart = midway - speed * nextPlan_.doubleSupportTime / 2;
    com_ = Quintic(t, now, end, {atNextStart, speed, 0.0});
}

GaitTargets WalkingGait::update(double t) {
    t = std::max(t, lastT_);
    lastT_ = t;
    stepBegan_ = false;
    GaitTargets targets;
    if (state_.step < 0) {
        targets.joints = home_;
        targets.soleX = feetX_;
        targets.comX = lastComX_;
        return targets;
    }
    while (!finished_ && t >= state_.stepStartTime + state_.plan.stepTime()) {
        const double next = state_.stepStartTime + state_.plan.stepTime();
        feetX_[robot::index(robot::other(state_.support))] = swingTo_;
        if (state_.closing) {
            finished_ = true;
            break;
        }
        beginStep(next);
        stepBegan_ = true;
    }

    std::array<double, 2> soleX = feetX_;
    const Side swing = robot::other(state_.support);
    double swingHeight = 0;
    if (finished_) {
        targets.comX = feetX_[0];
    } else {
        state_.timeInStep = t - state_.stepStartTime;
        state_.doubleSupport = state_.timeInStep < state_.plan.doubleSupportTime;
        if (!state_.doubleSupport) {
            // A cycloid: the foot leaves and lands with zero speed and zero height rate.
            const double s =
                (state_.timeInStep - state_.plan.doubleSupportTime) / state_.plan.singleSupportTime;
            soleX[robot::index(swing)] =
                swingFrom_ + (swingTo_ - swingFrom_) * (s - std::sin(2 * kPi * s) / (2 * kPi));
            swingHeight = design_.clearance * 0.5 * (1 - std::cos(2 * kPi * s));
        }
        targets.comX = com_.at(t).x;
    }
    lastComX_ = targets.comX;
    targets.soleX = soleX;
    targets.swingHeight = swingHeight;
    targets.joints = solvePosture(targets.comX, soleX, swing, swingHeight, &targets.ikReached);
    targets.joints[robot::index(JointId::Lateral)] = lateralAt(t);
    return targets;
}

robot::JointAngles WalkingGait::solvePosture(double comX, const std::array<double, 2>& soleX,
                                             Side swing, double swingHeight, bool* reached) const {
    // Find the hip position whose posture puts the CoM at comX: the CoM moves with the hips
    // (most of the mass is in the torso and pendulum), so a few fixed-point steps converge.
    robot::JointAngles q = home_; // the lateral pendulum's angle is set by the caller
    robot::RobotPose pose;
    double hipX = comX;
    *reached = true;
    for (int iteration = 0; iteration < 6; ++iteration) {
        bool allReached = true;
        for (Side side : {Side::Left, Side::Right}) {
            const double height = side == swing ? swingHeight : 0.0;
            const Eigen::Vector2d soleFromHip(soleX[robot::index(side)] - hipX,
                                              height - hipHeight_);
            const robot::LegSolution leg = ik_.solve(side, soleFromHip);
            allReached = allReached && leg.reached();
            const robot::Leg joints = robot::leg(side);
            q[robot::index(joints.hip)] = leg.angles.hipRad;
            q[robot::index(joints.knee)] = leg.angles.kneeRad;
            q[robot::index(joints.ankle)] = leg.angles.ankleRad;
        }
        *reached = allReached;
        kinematics_.solveFromTorso(q, robot::PlanarPose{{hipX, hipHeight_}, 0.0}, pose);
        const double error = comX - pose.comM.x();
        hipX += error;
        if (std::abs(error) < 1e-7) {
            break;
        }
    }
    return q;
}

double WalkingGait::lateralAt(double t) const {
    if (finished_ || state_.step < 0) {
        return 0.0;
    }
    const StepPlan& p = state_.plan;
    const double inStep = t - state_.stepStartTime;
    if (inStep < p.doubleSupportTime) {
        return lateralFrom_ +
               (lateralTo_ - lateralFrom_) * smootherstep(inStep / p.doubleSupportTime);
    }
    if (state_.closing) {
        // Back to the middle over the closing swing, as the feet come together.
        const double s = (inStep - p.doubleSupportTime) / p.singleSupportTime;
        return lateralTo_ * (1 - smootherstep((s - 0.5) * 2));
    }
    return lateralTo_;
}

} // namespace zmp::gait
