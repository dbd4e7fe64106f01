#include "gait/Gait.h"

#include <algorithm>

namespace zmp::gait {

namespace {

using robot::Side;

Side supportOf(long long step) {
    return step % 2 == 0 ? Side::Left : Side::Right;
}

} // namespace

double smootherstep(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (u * (6 * u - 15) + 10);
}

Gait::Gait(const robot::RobotDescription& description, double lateralAmplitude)
    : home_(description.homePosture())
    , lateralAmplitude_(lateralAmplitude) {}

void Gait::checkPlan(const StepPlan&) const {}

void Gait::start(double t, const StepPlan& plan, int steps, double x0) {
    feetX_ = {x0, x0};
    nextPlan_ = plan;
    stepsWanted_ = std::max(steps, 0);
    stopRequested_ = false;
    finished_ = false;
    state_ = StepState{};
    lastT_ = t;
    lastComX_ = x0;
    lateralTo_ = 0;
    enterStep(t);
    stepBegan_ = true;
}

void Gait::reset() {
    state_ = StepState{};
    feetX_ = {0.0, 0.0};
    stopRequested_ = false;
    stepBegan_ = false;
    finished_ = false;
    lastT_ = 0;
    lastComX_ = 0;
    lateralTo_ = 0;
}

void Gait::enterStep(double t) {
    const long long k = state_.step + 1;
    const bool closing = stopRequested_ || (stepsWanted_ > 0 && k >= stepsWanted_ - 1);
    const Side support = supportOf(k);
    state_ = StepState{k, true, support, t, 0.0, closing, nextPlan_};
    swingFrom_ = feetX_[robot::index(robot::other(support))];
    lateralFrom_ = lateralTo_;
    lateralTo_ = support == Side::Left ? lateralAmplitude_ : -lateralAmplitude_;
    swingTo_ = beginStep(t);
}

GaitTargets Gait::update(double t) {
    t = std::max(t, lastT_);
    lastT_ = t;
    stepBegan_ = false;
    GaitTargets targets;
    targets.soleX = feetX_;
    if (state_.step < 0) {
        targets.joints = home_;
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
        enterStep(next);
        stepBegan_ = true;
    }
    if (finished_) {
        // At rest, feet side by side: the standing posture there.
        targets.joints = standingPosture();
        targets.soleX = feetX_;
        targets.comX = feetX_[0];
    } else {
        state_.timeInStep = t - state_.stepStartTime;
        state_.doubleSupport = state_.timeInStep < state_.plan.doubleSupportTime;
        targets = legTargets(t);
    }
    lastComX_ = targets.comX;
    targets.joints[robot::index(robot::JointId::Lateral)] = lateralAt(t);
    return targets;
}

double Gait::lateralAt(double t) const {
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
