#include "control/ComStateController.h"

#include "control/Errors.h"
#include "control/TextInput.h"

#include <cmath>

namespace zmp::control {

namespace {

// Checked here, so that a refusal names this controller's gains, not the PD's it runs on.
const ComStateGains& checked(const ComStateGains& g) {
    if (!std::isfinite(g.kc_rad_per_m)) {
        throw InputError("com: kc must be a finite number");
    }
    if (!std::isfinite(g.kv_rad_s_per_m)) {
        throw InputError("com: kv must be a finite number");
    }
    if (!std::isfinite(g.derivativeTimeConstant_s) || g.derivativeTimeConstant_s < 0) {
        throw InputError("com: the derivative filter's time constant must be >= 0 s, got " +
                         formatExact(g.derivativeTimeConstant_s));
    }
    return g;
}

PdGains pdGainsOf(const ComStateGains& g) {
    PdGains pd;
    pd.kp_rad_per_m = g.kc_rad_per_m;
    pd.kd_rad_s_per_m = g.kv_rad_s_per_m;
    pd.derivativeTimeConstant_s = g.derivativeTimeConstant_s;
    return pd; // no output limit: the output stage saturates every controller's correction
}

} // namespace

ComStateController::ComStateController(const ComStateGains& gains)
    : gains_(checked(gains))
    , pd_(pdGainsOf(gains_)) {}

double ComStateController::correction(const ControlInput& input) {
    // A positive CoM error (the CoM ahead of the reference's) gives a positive correction, which
    // leans the robot back (docs/gait.md): the settled response moves the CoM back.
    ControlInput com;
    com.error_m = input.comError_m;
    com.errorChange_m = input.comErrorChange_m;
    com.period_s = input.period_s;
    return pd_.correction(com);
}

} // namespace zmp::control
