#pragma once

#include "control/Controller.h"
#include "control/PdController.h"

namespace zmp::control {

/// Feedback of the CoM's state (issue 15): c = K_c·x + K_v·v, x = x_com − x_com_ref, v its rate
/// low-pass filtered with time constant T, the CoM x_com from the measured joint angles (eq. 1)
/// in the support foot's frame, x_com_ref the reference's CoM.
///
/// This departs from the paper, whose controller (section V) corrects on the ZMP error and its
/// variation (e, Δe). On the simulated robot no ZMP-error PD lowered XN_RMS against no control
/// (docs/controller.md): a correction moves the ZMP the wrong way first, and the robot's sway on
/// its servos (1.5-2.1 Hz, where the ZMP answers 7-9 times as strongly as at rest) caps a ZMP
/// gain near 1.1-1.3 rad/m, a loop gain of 0.15 at the step frequency. The CoM answers the
/// correction without that resonance (1.2-2.2 times static at its peak), and the error the
/// designed gait makes is mostly its CoM lagging the reference's: with K_c 3 rad/m, K_v
/// 1 rad·s/m and T 45 ms, XN_RMS was 16-29 % lower than with no control at both of the paper's
/// gaits, every reference, seeds 1-3, every walk walked.
///
/// The law is the PD's on another error, so it is one: the derivative filter discretised as the
/// PD's (exact for an error that moves linearly within each period).
struct ComStateGains {
    double kc_rad_per_m = 0.0;
    double kv_rad_s_per_m = 0.0;
    double derivativeTimeConstant_s = 0.0;
};

class ComStateController final : public Controller {
public:
    /// Throws InputError naming the gain when one is not finite or T < 0.
    explicit ComStateController(const ComStateGains& gains);

    /// K_c·(comError) + K_v·(filtered comErrorChange / period); the ZMP error is not used.
    double correction(const ControlInput& input) override;
    void reset() override { pd_.reset(); }
    std::string_view kind() const override { return "com"; }

    const ComStateGains& gains() const { return gains_; }
    /// The filtered rate v of the CoM's error in the last period, in m/s.
    double filteredRate() const { return pd_.filteredDerivative(); }

private:
    ComStateGains gains_;
    PdController pd_;
};

} // namespace zmp::control
