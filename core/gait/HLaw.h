#pragma once

#include <optional>

namespace zmp::gait {

/// The amplitude law H(T_s) = slope * T_s + intercept, clamped to [0, 1] (eq. 11's shape).
/// The defaults are the paper's robot: H_e(T_s) = -0.13 T_s + 0.71, measured valid only for
/// T_s >= 1.5 s (link and servo limits). The law is robot-specific: operators set their own
/// slope and intercept or fit them (estimation/HLawFit.h).
struct LinearHLaw {
    double slope = -0.13;            ///< 1/s
    double intercept = 0.71;         ///< H at T_s = 0, before clamping
    double validFromSwingTime = 1.5; ///< s; below it the law is an extrapolation (a warning)

    /// The line's value at `swingTime` (s), before clamping.
    double line(double swingTime) const { return slope * swingTime + intercept; }
    /// H(T_s), clamped to [0, 1].
    double operator()(double swingTime) const;
    /// The swing time (s) at which the line reaches 0; nullopt for a flat line.
    std::optional<double> zeroSwingTime() const;
};

} // namespace zmp::gait
