#include "estimation/HLawFit.h"

#include "estimation/EstimationError.h"
#include "gait/ReferenceParameters.h"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace zmp::estimation {
namespace {

void requirePoint(const HPoint& point, std::size_t index) {
    const std::string where = "point " + std::to_string(index + 1) + ": ";
    if (auto problem = gait::checkRange(gait::limits::swingTime, point.swingTime)) {
        throw EstimationError(where + problem->message);
    }
    if (auto problem = gait::checkRange(gait::limits::constantH, point.h)) {
        throw EstimationError(where + problem->message);
    }
}

} // namespace

HLawFit fitHLaw(std::span<const HPoint> points) {
    const auto n = static_cast<Eigen::Index>(points.size());
    Eigen::MatrixX2d a(n, 2);
    Eigen::VectorXd h(n);
    bool distinct = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
        requirePoint(points[i], i);
        const auto row = static_cast<Eigen::Index>(i);
        a(row, 0) = points[i].swingTime;
        a(row, 1) = 1.0;
        h(row) = points[i].h;
        distinct = distinct || points[i].swingTime != points[0].swingTime;
    }
    if (!distinct) {
        throw EstimationError(
            "fitting the H law needs points at two different swing times at least");
    }
    const Eigen::Vector2d line = a.colPivHouseholderQr().solve(h);
    HLawFit fit{};
    fit.law.slope = line(0);
    fit.law.intercept = line(1);
    fit.residualRms = std::sqrt((a * line - h).squaredNorm() / static_cast<double>(n));
    fit.points = static_cast<int>(n);
    return fit;
}

} // namespace zmp::estimation
