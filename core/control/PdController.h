#pragma once

#include "control/Controller.h"

#include <limits>

namespace zmp::control {

/// The teacher of the paper's SVR (section V) and a controller of its own:
///   c = kp e + kd d,   T d' + d = de/dt,   c clamped to [-limit, limit].
/// The derivative de/dt is taken as Δe / period and low-pass filtered with time constant T
/// (T = 0: no filtering). The filter is discretised exactly for an error that moves linearly
/// within each period (d_k = a d_{k-1} + (1 - a) Δe/dt, a = exp(-dt/T)), so the output equals
/// the continuous PD's response at every sample instant. The paper gives no gains: the sign and
/// size of kp and kd belong to the robot (what sign of correction moves the ZMP back).
struct PdGains {
    double kp_rad_per_m = 0.0;
    double kd_rad_s_per_m = 0.0;
    double derivativeTimeConstant_s = 0.0;
    double outputLimit_rad = std::numeric_limits<double>::infinity();
};

class PdController final : public Controller {
public:
    /// Throws InputError naming the gain when one is not finite, T < 0 or the limit <= 0.
    explicit PdController(const PdGains& gains);

    double correction(const ControlInput& input) override;
    void reset() override { derivative_ = 0.0; }
    std::string_view kind() const override { return "pd"; }

    const PdGains& gains() const { return gains_; }
    /// The filtered derivative d of the last period, in m/s.
    double filteredDerivative() const { return derivative_; }

private:
    PdGains gains_;
    double derivative_ = 0.0;
};

} // namespace zmp::control
