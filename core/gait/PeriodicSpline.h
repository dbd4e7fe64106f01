#pragma once

#include <vector>

namespace zmp::gait {

/// The periodic cubic spline through (x_i, y_i), i = 0..n-1, period P (x_0 <= x < x_0 + P):
/// twice continuously differentiable everywhere, the seam included, so a joint driven by it has
/// no jump in acceleration. Nodes need not be evenly spaced.
class PeriodicSpline {
public:
    PeriodicSpline() = default;
    /// Throws std::invalid_argument unless n >= 3, x strictly increasing, x_{n-1} < x_0 + P.
    PeriodicSpline(std::vector<double> x, std::vector<double> y, double period);

    /// The value at any x (taken modulo the period).
    double operator()(double x) const;
    /// The mean over one period (the exact integral of the cubic pieces over P).
    double mean() const { return mean_; }

private:
    std::vector<double> x_;
    std::vector<double> y_;
    std::vector<double> m_; ///< second derivatives at the nodes
    double period_ = 1;
    double mean_ = 0;
};

} // namespace zmp::gait
