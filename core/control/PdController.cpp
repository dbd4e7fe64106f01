#include "control/PdController.h"

#include "control/Errors.h"
#include "control/TextInput.h"

#include <algorithm>
#include <cmath>

namespace zmp::control {

PdController::PdController(const PdGains& gains)
    : gains_(gains) {
    if (!std::isfinite(gains_.kp_rad_per_m)) {
        throw InputError("pd: kp must be a finite number");
    }
    if (!std::isfinite(gains_.kd_rad_s_per_m)) {
        throw InputError("pd: kd must be a finite number");
    }
    if (!std::isfinite(gains_.derivativeTimeConstant_s) || gains_.derivativeTimeConstant_s < 0) {
        throw InputError("pd: the derivative filter's time constant must be >= 0 s, got " +
                         formatExact(gains_.derivativeTimeConstant_s));
    }
    if (!(gains_.outputLimit_rad > 0)) {
        throw InputError("pd: the output limit must be > 0 rad, got " +
                         formatExact(gains_.outputLimit_rad));
    }
}

double PdController::correction(const ControlInput& input) {
    // A period that is not positive carries no rate: hold the filtered derivative.
    if (input.period_s > 0 && std::isfinite(input.period_s)) {
        const double rate = input.errorChange_m / input.period_s;
        const double tau = gains_.derivativeTimeConstant_s;
        if (tau > 0) {
            const double a = std::exp(-input.period_s / tau);
            derivative_ = a * derivative_ + (1.0 - a) * rate;
        } else {
            derivative_ = rate;
        }
    }
    const double c = gains_.kp_rad_per_m * input.error_m + gains_.kd_rad_s_per_m * derivative_;
    return std::clamp(c, -gains_.outputLimit_rad, gains_.outputLimit_rad);
}

} // namespace zmp::control
