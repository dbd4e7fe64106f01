#pragma once

#include "gait/Gait.h"
#include "gait/ReferenceParameters.h"
#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"

#include <span>
#include <vector>

namespace zmp::loop {

/// What a set of balance parameters (makeBalanceParameterModel) means for the gait and the
/// references: the one translation the loop's pipeline and the console's preview both use, so
/// that what is previewed is what is walked.

/// The step plan: the double support is 2·T0/DSP of the step time T0 = T_ds + T_s (eq. 2), so
/// T0 = T_s·DSP/(DSP − 2) (docs/gait.md).
gait::StepPlan stepPlan(const ParameterModel& model, std::span<const double> values);

/// The half foot length b of `robot` (m): its left foot's length / 2 (the feet are alike).
double halfFoot(const robot::RobotDescription& robot);

/// The reference parameters (eqs. 2, 4-5, 7-8, 11) of the plan above for `robot` (its half
/// foot). Not checked: gait::Reference's constructor checks them.
gait::ReferenceParameters referenceParameters(const ParameterModel& model,
                                              std::span<const double> values,
                                              const robot::RobotDescription& robot);

} // namespace zmp::loop
