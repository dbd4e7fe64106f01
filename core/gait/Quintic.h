#pragma once

namespace zmp::gait {

/// A fifth-order polynomial in time joining two states (position, velocity, acceleration):
/// the smoothest simple path with no jump in acceleration at either end. A line when both ends
/// move at the slope between them with no acceleration.
class Quintic {
public:
    struct State {
        double x = 0;
        double v = 0;
        double a = 0;
    };

    Quintic() = default;
    Quintic(double t0, State from, double t1, State to);

    /// The state at t; before t0 the start state, after t1 the end state moving on at its
    /// velocity (so that a late replan never sees a jump).
    State at(double t) const;
    double startTime() const { return t0_; }
    double endTime() const { return t0_ + duration_; }

private:
    double t0_ = 0;
    double duration_ = 0;
    double c_[6] = {0, 0, 0, 0, 0, 0};
    State end_;
};

} // namespace zmp::gait
