#pragma once

#include "gait/HLaw.h"

#include <span>
#include <string>

namespace zmp::estimation {

/// A measured amplitude: H_e (eq. 10) of a walk with swing time T_s (Table 1's rows).
struct HPoint {
    double swingTime; ///< s
    double h;
};

struct HLawFit {
    gait::LinearHLaw law; ///< slope and intercept fitted; validity limit left at its default
    double residualRms;   ///< sqrt(mean((H - line(T_s))^2)) over the points
    int points;
};

/// The least span of swing times a line is fitted through (*our choice*: a walk's T_s is known
/// to a control period, 10 ms; points closer than 1 ms make the slope noise, 1e-12 s apart a
/// wrong line).
inline constexpr double kMinSwingTimeSpread_s = 1e-3;

/// Why `h` is no point of an H law, or empty when it is one (finite, in [0, 1]). H_e (eq. 10)
/// is half the mean swing range of the ZMP normalised by X_S; above 1 the measured ZMP went
/// beyond the sensors' reach: it left the foot (the robot tipped over the sole's edge, the
/// sensors read a fall) or X_S is not this robot's. Such a walk measures no H.
std::string hPointProblem(double h);

/// The least-squares line H = slope*T_s + intercept through `points` (eq. 11 is the line
/// through Table 1's two points); points of one H give a slope of exactly 0. Throws
/// EstimationError for fewer than two distinct swing times, swing times spanning less than
/// kMinSwingTimeSpread_s, a non-finite value, T_s outside limits::swingTime or an H
/// outside [0, 1] (hPointProblem's message).
HLawFit fitHLaw(std::span<const HPoint> points);

} // namespace zmp::estimation
