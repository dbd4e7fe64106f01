#pragma once
// The paper's published results (Tables 1 and 2, eq. 11), set beside ours by every experiment
// (docs/results.md). The one home of these numbers.

#include <optional>
#include <string_view>

namespace zmp::experiment::paper {

/// Table 1: α_e and H_e of the paper's robot, 0.07 m steps.
struct Table1Row {
    double swingTime_s;
    double alphaE;
    double hE;
};
inline constexpr Table1Row kTable1[] = {{1.8, 0.13, 0.48}, {2.4, 0.12, 0.40}};
/// Eq. 11 and the α_e the paper designed with (section IV).
inline constexpr double kHSlope = -0.13;
inline constexpr double kHIntercept = 0.71;
inline constexpr double kAlphaE = 0.125;

/// Table 2: XN_RMS and NM_RMS (degrees) by gait and reference, with the paper's SVR.
struct Table2Row {
    double stepLength_m;
    double swingTime_s;
    std::string_view reference;
    double xnRms;
    double nmRmsDeg;
};
inline constexpr Table2Row kTable2[] = {
    {0.07, 2.0, "fixed", 0.203, 4.652},    {0.07, 2.0, "kurt", 0.239, 4.351},
    {0.07, 2.0, "proposed", 0.187, 4.035}, {0.12, 2.9, "fixed", 0.167, 22.739},
    {0.12, 2.9, "kurt", 0.240, 21.853},    {0.12, 2.9, "proposed", 0.162, 21.843},
};

/// The paper's Table 1 row at `swingTime_s`, if it has one.
inline std::optional<Table1Row> table1At(double swingTime_s) {
    for (const auto& r : kTable1) {
        if (r.swingTime_s == swingTime_s) {
            return r;
        }
    }
    return std::nullopt;
}

/// The paper's Table 2 cell, if it has one (the paper reports the SVR only).
inline std::optional<Table2Row> table2At(double stepLength_m, double swingTime_s,
                                         std::string_view reference) {
    for (const auto& r : kTable2) {
        if (r.stepLength_m == stepLength_m && r.swingTime_s == swingTime_s &&
            r.reference == reference) {
            return r;
        }
    }
    return std::nullopt;
}

} // namespace zmp::experiment::paper
