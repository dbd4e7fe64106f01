#include "loop/ReferencePlan.h"

#include "loop/BalanceParameters.h"

namespace zmp::loop {
namespace {

double valueOf(const ParameterModel& model, std::span<const double> values, const char* name) {
    return values[model.indexOf(name)];
}

} // namespace

gait::StepPlan stepPlan(const ParameterModel& model, std::span<const double> values) {
    // The paper gives T_s (swing) for the robot and T0 with DSP for the references; one walk
    // needs both to agree.
    const double swing = valueOf(model, values, param::kSwingTime);
    const double dsp = valueOf(model, values, param::kDsp);
    const double stepTime = swing * dsp / (dsp - 2.0);
    return {stepTime - swing, swing, valueOf(model, values, param::kStepLength)};
}

double halfFoot(const robot::RobotDescription& robot) {
    return robot.link(robot::LinkId::LeftFoot).lengthM / 2;
}

gait::ReferenceParameters referenceParameters(const ParameterModel& model,
                                              std::span<const double> values,
                                              const robot::RobotDescription& robot) {
    gait::ReferenceParameters r;
    const auto kind = gait::referenceKindFromString(model.choice(values, param::kReference));
    r.kind = kind.value_or(gait::ReferenceKind::Proposed);
    const gait::StepPlan plan = stepPlan(model, values);
    r.stepLength = plan.stepLength;
    r.halfFoot = halfFoot(robot);
    r.stepTime = plan.stepTime();
    r.dsp = valueOf(model, values, param::kDsp);
    r.omega = valueOf(model, values, param::kOmega);
    r.alpha = valueOf(model, values, param::kAlpha);
    r.swingTime = plan.singleSupportTime;
    if (model.choice(values, param::kHMode) == "constant") {
        r.constantH = valueOf(model, values, param::kH);
    }
    r.hLaw.slope = valueOf(model, values, param::kHSlope);
    r.hLaw.intercept = valueOf(model, values, param::kHIntercept);
    return r;
}

} // namespace zmp::loop
