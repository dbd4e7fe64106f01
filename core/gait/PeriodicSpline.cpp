#include "gait/PeriodicSpline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace zmp::gait {

namespace {

/// Solves the cyclic tridiagonal system a_i z_{i-1} + b_i z_i + c_i z_{i+1} = r_i (indices
/// modulo n) by the Thomas algorithm and the Sherman-Morrison correction for the two corner
/// elements (a_0 and c_{n-1}).
std::vector<double> solveCyclic(std::vector<double> a, std::vector<double> b, std::vector<double> c,
                                const std::vector<double>& r) {
    const std::size_t n = b.size();
    if (n < 3 || a.size() != n || c.size() != n || r.size() != n) {
        // The constructor checks this; said here too so that no path indexes an empty vector.
        throw std::invalid_argument("PeriodicSpline: a cyclic system needs 3 or more equations");
    }
    const double gamma = -b[0];
    const double alpha = c[n - 1]; // the lower-left corner
    const double beta = a[0];      // the upper-right corner
    std::vector<double> bb = b;
    bb[0] -= gamma;
    bb[n - 1] -= alpha * beta / gamma;
    const auto thomas = [&](std::vector<double> rhs) {
        std::vector<double> cp(n);
        std::vector<double> x(n);
        cp[0] = c[0] / bb[0];
        rhs[0] /= bb[0];
        for (std::size_t i = 1; i < n; ++i) {
            const double denom = bb[i] - a[i] * cp[i - 1];
            cp[i] = c[i] / denom;
            rhs[i] = (rhs[i] - a[i] * rhs[i - 1]) / denom;
        }
        x[n - 1] = rhs[n - 1];
        for (std::size_t i = n - 1; i-- > 0;) {
            x[i] = rhs[i] - cp[i] * x[i + 1];
        }
        return x;
    };
    const std::vector<double> y = thomas(r);
    std::vector<double> u(n, 0.0);
    u[0] = gamma;
    u[n - 1] = alpha;
    const std::vector<double> q = thomas(u);
    const double factor = (y[0] + beta * y[n - 1] / gamma) / (1 + q[0] + beta * q[n - 1] / gamma);
    std::vector<double> z(n);
    for (std::size_t i = 0; i < n; ++i) {
        z[i] = y[i] - factor * q[i];
    }
    return z;
}

} // namespace

PeriodicSpline::PeriodicSpline(std::vector<double> x, std::vector<double> y, double period)
    : x_(std::move(x))
    , y_(std::move(y))
    , period_(period) {
    const std::size_t n = x_.size();
    if (n < 3 || y_.size() != n || !(period > 0) || !(x_.back() < x_.front() + period)) {
        throw std::invalid_argument("PeriodicSpline: needs 3 or more nodes within one period");
    }
    std::vector<double> h(n);
    for (std::size_t i = 0; i < n; ++i) {
        h[i] = (i + 1 < n ? x_[i + 1] : x_[0] + period_) - x_[i];
        if (!(h[i] > 0)) {
            throw std::invalid_argument("PeriodicSpline: the nodes must increase strictly");
        }
    }
    // Continuity of the first derivative at node i (h_{i-1} before it, h_i after it):
    // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
    //   = 6 ((y_{i+1} - y_i) / h_i - (y_i - y_{i-1}) / h_{i-1}).
    std::vector<double> a(n);
    std::vector<double> b(n);
    std::vector<double> c(n);
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t prev = (i + n - 1) % n;
        const std::size_t next = (i + 1) % n;
        a[i] = h[prev];
        b[i] = 2 * (h[prev] + h[i]);
        c[i] = h[i];
        r[i] = 6 * ((y_[next] - y_[i]) / h[i] - (y_[i] - y_[prev]) / h[prev]);
    }
    m_ = solveCyclic(a, b, c, r);
    // Each piece integrates to h (y_i + y_{i+1}) / 2 - h^3 (M_i + M_{i+1}) / 24.
    double integral = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t next = (i + 1) % n;
        integral += h[i] * (y_[i] + y_[next]) / 2 - h[i] * h[i] * h[i] * (m_[i] + m_[next]) / 24;
    }
    mean_ = integral / period_;
}

double PeriodicSpline::operator()(double x) const {
    const std::size_t n = x_.size();
    double u = std::fmod(x - x_[0], period_);
    if (u < 0) {
        u += period_;
    }
    u += x_[0];
    // The piece [x_i, x_{i+1}), the last one wrapping to x_0 + P.
    const auto it = std::upper_bound(x_.begin(), x_.end(), u);
    const std::size_t i = it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
    const std::size_t next = (i + 1) % n;
    const double x1 = i + 1 < n ? x_[i + 1] : x_[0] + period_;
    const double h = x1 - x_[i];
    const double left = x1 - u;
    const double right = u - x_[i];
    return m_[i] * left * left * left / (6 * h) + m_[next] * right * right * right / (6 * h) +
           (y_[i] / h - m_[i] * h / 6) * left + (y_[next] / h - m_[next] * h / 6) * right;
}

} // namespace zmp::gait
