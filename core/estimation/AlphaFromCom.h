#pragma once

#include "gait/ReferenceParameters.h"

#include <span>

namespace zmp::estimation {

/// A sample of a trajectory: time (s) and x (m, world frame).
struct TimedValue {
    double t;
    double x;
};

/// Eq. 6: alpha = (X_CoM_sim(0) - X_CoM_old(0)) / B, X_CoM_old being Kurt's CoM (eq. 2) for p's
/// B, b, T0, omega_n, DSP (and series terms, 0 = closed form). Throws EstimationError for B = 0
/// or a non-finite CoM, gait::ParameterError for bad parameters.
double alphaFromCom(double comAtZero, const gait::ReferenceParameters& p);

/// Eq. 6 on a CoM trajectory (times strictly increasing): since X_CoM_old(t + T0) =
/// X_CoM_old(t) + B, eq. 6 holds at every t = k*T0 (the centre of each double support); it is
/// applied at every such t the trajectory spans, interpolating linearly, and averaged. A
/// trajectory around t = 0 only is eq. 6 as printed. Throws EstimationError when the trajectory
/// spans no k*T0, is unordered or has a non-finite sample.
double alphaFromCom(std::span<const TimedValue> com, const gait::ReferenceParameters& p);

} // namespace zmp::estimation
