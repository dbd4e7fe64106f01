#include "estimation/HLawFit.h"

#include "estimation/EstimationError.h"
#include "gait/ReferenceParameters.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace zmp::estimation {
namespace {

void requirePoint(const HPoint& point, std::size_t index) {
    const std::string where = "point " + std::to_string(index + 1) + ": ";
    if (auto problem = gait::checkRange(gait::limits::swingTime, point.swingTime)) {
        throw EstimationError(where + problem->message);
    }
    if (const std::string problem = hPointProblem(point.h); !problem.empty()) {
        throw EstimationError(where + problem);
    }
}

} // namespace

std::string hPointProblem(double h) {
    auto problem = gait::checkRange(gait::limits::constantH, h);
    if (!problem) {
        return {};
    }
    if (std::isfinite(h) && h > 1.0) {
        // eq. 10: H_e = mean swing range / 2 of X_ZMP / X_S; more than 1 is more than the sole.
        return problem->message +
               ": the measured ZMP swung beyond the force sensors' reach +-X_S, so it left the "
               "foot (the robot tipped over the sole's edge) or X_S is not this robot's; such a "
               "walk measures no H";
    }
    if (std::isfinite(h)) {
        return problem->message + ": H_e (eq. 10) is half a range, never negative";
    }
    return problem->message;
}

HLawFit fitHLaw(std::span<const HPoint> points) {
    if (points.size() < 2) {
        throw EstimationError(
            "fitting the H law needs points at two different swing times at least");
    }
    double tMin = points[0].swingTime;
    double tMax = points[0].swingTime;
    bool flat = true; // every H the same: the line is flat, exactly
    for (std::size_t i = 0; i < points.size(); ++i) {
        requirePoint(points[i], i);
        tMin = std::min(tMin, points[i].swingTime);
        tMax = std::max(tMax, points[i].swingTime);
        flat = flat && points[i].h == points[0].h;
    }
    if (tMax == tMin) {
        throw EstimationError(
            "fitting the H law needs points at two different swing times at least");
    }
    if (tMax - tMin < kMinSwingTimeSpread_s) {
        std::ostringstream message; // the classic locale: '.' whatever the user's is
        message << "the swing times span " << std::setprecision(3) << (tMax - tMin) * 1e3
                << " ms only: a line through them is ill-conditioned (its slope is noise); "
                   "give points at least "
                << kMinSwingTimeSpread_s * 1e3 << " ms apart";
        throw EstimationError(message.str());
    }
    // Least squares about the means (eq. 11 is the line through two such points): centred,
    // the normal equations stay well conditioned whatever the magnitude of T_s.
    const auto n = static_cast<double>(points.size());
    double tMean = 0;
    double hMean = 0;
    for (const HPoint& p : points) {
        tMean += p.swingTime / n;
        hMean += p.h / n;
    }
    double stt = 0;
    double sth = 0;
    for (const HPoint& p : points) {
        stt += (p.swingTime - tMean) * (p.swingTime - tMean);
        sth += (p.swingTime - tMean) * (p.h - hMean);
    }
    HLawFit fit{};
    fit.law.slope = flat ? 0.0 : sth / stt;
    fit.law.intercept = flat ? points[0].h : hMean - fit.law.slope * tMean;
    double squares = 0;
    for (const HPoint& p : points) {
        const double r = p.h - (fit.law.slope * p.swingTime + fit.law.intercept);
        squares += r * r;
    }
    fit.residualRms = std::sqrt(squares / n);
    fit.points = static_cast<int>(points.size());
    return fit;
}

} // namespace zmp::estimation
