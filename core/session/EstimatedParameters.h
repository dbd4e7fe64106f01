#pragma once

#include "estimation/SwingEstimate.h"
#include "gait/HLaw.h"
#include "loop/ParameterSet.h"

#include <string>
#include <vector>

namespace zmp::session {

/// A pending parameter set with measured values put in, and what was put in or left out, in
/// words for the operator. Nothing here applies anything: the caller shows `set` as pending.
struct EstimatedParameters {
    loop::ParameterSet set;
    std::vector<std::string> changes; ///< "α = 0.125 (α_e, eq. 9)", one a value set
    std::vector<std::string> leftOut; ///< a measured value not put in, and why
};

/// What to do with an H_e outside [0, 1] (the measured ZMP left the foot, eq. 10): leave H as
/// it is, or, when the operator chooses it, put in H_e clamped to [0, 1] as the H law is (eq. 11).
enum class OutOfRangeH { Leave, Clamp };

/// α_e and H_e (eqs. 9-10) into `pending` (makeBalanceParameterModel's) as the paper uses them:
/// α = α_e, H = H_e as a constant H (docs/reference.md), and the proposed reference (eqs. 7-8),
/// the one shaped by both, when another is chosen. An undefined α_e, a value outside its
/// parameter's range and an H_e outside [0, 1] (unless `outOfRange` is Clamp) are left out, in
/// `leftOut` with why; what is left is still put in.
EstimatedParameters withEstimate(const loop::ParameterSet& pending,
                                 const estimation::SwingEstimate& estimate,
                                 OutOfRangeH outOfRange = OutOfRangeH::Leave);

/// The H law's slope and intercept (eq. 11's form) into `pending`, H taken from the law, and the
/// proposed reference (the one the law is for) when another is chosen. A slope or intercept
/// outside its parameter's range puts nothing in (`leftOut` says why): half a law is no law.
EstimatedParameters withHLaw(const loop::ParameterSet& pending, const gait::LinearHLaw& law);

} // namespace zmp::session
