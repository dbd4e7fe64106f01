#pragma once

#include "gait/HLaw.h"
#include "gait/ParameterCheck.h"
#include "gait/ReferenceKind.h"

#include <optional>
#include <vector>

namespace zmp::gait {

/// Every parameter of the X_ZMP / X_CoM references (eqs. 2, 4-5, 7-8), in SI units.
/// The defaults are the paper's Fig. 3 values with the robot's H law (eq. 11).
struct ReferenceParameters {
    ReferenceKind kind = ReferenceKind::Proposed;
    double stepLength = 0.07;        ///< B, m: foot k is centred at x = k*B
    double halfFoot = 0.055;         ///< b, m
    double stepTime = 1.0;           ///< T0, s: step k's double support is centred on t = k*T0
    double omega = 6.02;             ///< omega_n, rad/s (lipmOmega() gives it from z_c and g)
    double dsp = 20.0;               ///< DSP: the double support lasts 2*T0/DSP
    double alpha = 0.1;              ///< alpha, the forward shift (fraction of B)
    double swingTime = 2.0;          ///< T_s, s: enters only through H(T_s)
    std::optional<double> constantH; ///< H when set; otherwise hLaw(swingTime)
    LinearHLaw hLaw;                 ///< H(T_s) when no constant H is set
    int terms = 0; ///< 0: the exact closed form; N > 0: the printed series cut after N terms

    /// The H the proposed reference uses: constantH, or hLaw(swingTime) clamped to [0, 1].
    double h() const { return constantH ? *constantH : hLaw(swingTime); }
};

/// The ranges checkParameters enforces (docs/reference.md explains the choices).
namespace limits {
inline constexpr ParameterRange stepLength{"step-length", "step length B", 0.0, 1.0, "m"};
inline constexpr ParameterRange halfFoot{"half-foot", "half foot length b", 0.001, 0.5, "m"};
inline constexpr ParameterRange stepTime{"step-time", "step time T0", 0.05, 60.0, "s"};
inline constexpr ParameterRange omega{"omega", "LIPM natural frequency omega_n", 0.1, 100.0,
                                      "rad/s"};
inline constexpr ParameterRange comHeight{"com-height", "CoM height z_c", 0.001, 100.0, "m"};
inline constexpr ParameterRange gravity{"gravity", "gravity g", 0.1, 100.0, "m/s^2"};
// DSP >= 2 keeps the double support window 2*T0/DSP within one step time.
inline constexpr ParameterRange dsp{"dsp", "double support parameter DSP", 2.0, 1.0e6, ""};
inline constexpr ParameterRange alpha{"alpha", "shift parameter alpha", -1.0, 1.0, ""};
inline constexpr ParameterRange swingTime{"swing-time", "swing time T_s", 0.01, 60.0, "s"};
inline constexpr ParameterRange constantH{"h", "amplitude parameter H", 0.0, 1.0, ""};
inline constexpr ParameterRange hSlope{"h-slope", "H law slope", -10.0, 10.0, "1/s"};
inline constexpr ParameterRange hIntercept{"h-intercept", "H law intercept", -10.0, 10.0, ""};
inline constexpr ParameterRange hValidFrom{"h-valid-from", "H law validity limit", 0.0, 60.0, "s"};
inline constexpr ParameterRange terms{"terms", "series terms N", 0.0, 1.0e6, ""};
} // namespace limits

/// Every error (a refused value) and warning (a doubtful one, still used) in `p`. Warnings:
/// the H law used below its validity limit (eq. 11: T_s >= 1.5 s on the paper's robot), and
/// the law clamped to 0 or 1.
std::vector<ParameterProblem> checkParameters(const ReferenceParameters& p);

/// Throws ParameterError listing every error in `p`; returns its warnings.
std::vector<ParameterProblem> requireValid(const ReferenceParameters& p);

/// omega_n = sqrt(g / z_c), the LIPM's natural frequency; throws ParameterError when z_c, g or
/// the result is out of range.
double lipmOmega(double comHeight, double gravity);

} // namespace zmp::gait
