#pragma once
// An independent evaluation of the references, in long double, for tests and the benchmark.
// It shares no code with core/gait: the ZMP is computed as the paper's Fourier sum is known to
// be (equations.md, "Facts that follow"): the heel-to-toe sawtooth plus ramp, averaged over a
// window of width 2*T0/DSP, the average integrated exactly piece by piece. The CoM solves
// x'' = omega^2 (x - p) segment by segment: on each linear piece of p, x = p + A cosh + C sinh;
// the four coefficients come from continuity of x and x' and from periodicity, a 4x4 system.

#include <Eigen/Dense>

#include <cmath>

namespace zmp::test {

class ReferenceOracle {
public:
    using Real = long double;

    /// B, T0, omega_n, DSP > 2, and the kind's shift and half range (for foot k the
    /// unsmoothed ZMP runs from k*B + shift - halfRange to k*B + shift + halfRange).
    ReferenceOracle(Real stepLength, Real stepTime, Real omega, Real dsp, Real shift,
                    Real halfRange)
        : b_(stepLength)
        , t0_(stepTime)
        , w_(omega)
        , window_(2 * stepTime / dsp)
        , shift_(shift)
        , half_(halfRange) {
        solveCorners();
    }

    /// The sawtooth plus ramp before smoothing: foot k = floor(t/T0) from heel to toe.
    Real raw(Real t) const {
        const Real k = std::floor(t / t0_);
        return onFoot(k, t);
    }

    /// The window's average of raw(), integrated exactly (raw is linear between jumps).
    Real zmp(Real t) const {
        const Real from = t - window_ / 2;
        const Real to = t + window_ / 2;
        Real integral = 0;
        for (Real k = std::floor(from / t0_); k * t0_ < to; k += 1) {
            const Real a = std::max(from, k * t0_);
            const Real c = std::min(to, (k + 1) * t0_);
            if (c > a) {
                integral += (c - a) * (onFoot(k, a) + onFoot(k, c)) / 2;
            }
        }
        return integral / window_;
    }

    /// The LIPM's periodic CoM for zmp().
    Real com(Real t) const {
        // Segments of p: [0, T_ds) double support and [T_ds, T0) single support, s = time
        // since the double support began.
        const Real shifted = t + window_ / 2;
        const Real s = shifted - std::floor(shifted / t0_) * t0_;
        Real d = 0;
        if (s < window_) {
            d = c_(0) * std::cosh(w_ * s) + c_(1) * std::sinh(w_ * s);
        } else {
            d = c_(2) * std::cosh(w_ * (s - window_)) + c_(3) * std::sinh(w_ * (s - window_));
        }
        return zmp(t) + d;
    }

private:
    Real onFoot(Real k, Real t) const {
        const Real tau = t / t0_ - k;
        return k * b_ + shift_ + half_ * (2 * tau - 1);
    }

    void solveCorners() {
        // Slopes of p on each segment, from p itself.
        const Real h = window_ / 2;
        const Real slopeDouble = (zmp(h) - zmp(-h)) / window_;
        const Real slopeSingle = (zmp(t0_ - h) - zmp(h)) / (t0_ - window_);
        // x' is continuous, so d' = x' - p' jumps by minus p's change of slope.
        const Real jumpAtStart = -(slopeDouble - slopeSingle); // at s = 0 (and T0)
        const Real jumpAtEnd = -(slopeSingle - slopeDouble);   // at s = T_ds
        const Real ch1 = std::cosh(w_ * window_), sh1 = std::sinh(w_ * window_);
        const Real ch2 = std::cosh(w_ * (t0_ - window_)), sh2 = std::sinh(w_ * (t0_ - window_));
        // Unknowns (A1, C1, A2, C2): d = A1 cosh(w s) + C1 sinh(w s) in double support,
        // d = A2 cosh(w (s - T_ds)) + C2 sinh(w (s - T_ds)) in single support.
        Eigen::Matrix<Real, 4, 4> m;
        Eigen::Matrix<Real, 4, 1> rhs;
        m << ch1, sh1, -1, 0,            // d continuous at T_ds
            -w_ * sh1, -w_ * ch1, 0, w_, // d' jumps at T_ds
            -1, 0, ch2, sh2,             // d(T0) = d(0): periodic
            0, w_, -w_ * sh2, -w_ * ch2; // d' jumps at T0 = 0
        rhs << 0, jumpAtEnd, 0, jumpAtStart;
        c_ = m.fullPivLu().solve(rhs);
    }

    Real b_, t0_, w_, window_, shift_, half_;
    Eigen::Matrix<Real, 4, 1> c_;
};

} // namespace zmp::test
