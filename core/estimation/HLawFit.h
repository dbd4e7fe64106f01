#pragma once

#include "gait/HLaw.h"

#include <span>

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

/// The least-squares line H = slope*T_s + intercept through `points` (eq. 11 is the line
/// through Table 1's two points); points of one H give a slope of exactly 0. Throws
/// EstimationError for fewer than two distinct swing times, swing times spanning less than
/// kMinSwingTimeSpread_s, a non-finite value, T_s outside limits::swingTime or H outside
/// [0, 1].
HLawFit fitHLaw(std::span<const HPoint> points);

} // namespace zmp::estimation
