#include "gait/Quintic.h"

#include <stdexcept>

namespace zmp::gait {

Quintic::Quintic(double t0, State from, double t1, State to)
    : t0_(t0)
    , duration_(t1 - t0)
    , end_(to) {
    if (!(duration_ > 0)) {
        throw std::invalid_argument("Quintic: the end time must follow the start time");
    }
    // Coefficients of x(s) = Σ c_i s^i, s in [0, T], from the six boundary conditions.
    const double T = duration_;
    const double T2 = T * T;
    const double T3 = T2 * T;
    const double T4 = T3 * T;
    const double T5 = T4 * T;
    const double dx = to.x - from.x;
    c_[0] = from.x;
    c_[1] = from.v;
    c_[2] = from.a / 2;
    c_[3] = (20 * dx - (8 * to.v + 12 * from.v) * T - (3 * from.a - to.a) * T2) / (2 * T3);
    c_[4] = (-30 * dx + (14 * to.v + 16 * from.v) * T + (3 * from.a - 2 * to.a) * T2) / (2 * T4);
    c_[5] = (12 * dx - 6 * (to.v + from.v) * T + (to.a - from.a) * T2) / (2 * T5);
}

Quintic::State Quintic::at(double t) const {
    double s = t - t0_;
    if (s <= 0) {
        return {c_[0], c_[1], 2 * c_[2]};
    }
    if (s >= duration_) {
        return {end_.x + end_.v * (s - duration_), end_.v, 0.0};
    }
    const double x = c_[0] + s * (c_[1] + s * (c_[2] + s * (c_[3] + s * (c_[4] + s * c_[5]))));
    const double v = c_[1] + s * (2 * c_[2] + s * (3 * c_[3] + s * (4 * c_[4] + s * 5 * c_[5])));
    const double a = 2 * c_[2] + s * (6 * c_[3] + s * (12 * c_[4] + s * 20 * c_[5]));
    return {x, v, a};
}

} // namespace zmp::gait
