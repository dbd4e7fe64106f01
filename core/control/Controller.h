#pragma once

#include <string_view>

namespace zmp::control {

/// What a controller sees in one control period (SI units). Every controller gets the whole
/// input and reads what its law uses: the ZMP error (none, pd, svr: the paper's section V) or
/// the CoM's (com).
struct ControlInput {
    double error_m = 0.0;       ///< e = X_ZMP - X_ZMP_ref
    double errorChange_m = 0.0; ///< Δe: e of this period minus e of the previous one
    double period_s = 0.0;      ///< the period's length, > 0
    double comError_m = 0.0;    ///< x_com - x_com_ref: the measured CoM (eq. 1) - the reference's
    /// its change over one period, low-passed by the loop (first order, 45 ms: a change of 1 mm
    /// a period held steady reads 1 mm)
    double comErrorChange_m = 0.0;
};

/// A balance controller (paper, section V): once per control period, the ZMP error and its
/// variation (or the CoM's error) in, one angle correction out, before the output stage splits
/// it between torso and ankle. Implementations: NoController, PdController, SvrController,
/// ComStateController.
class Controller {
public:
    virtual ~Controller() = default;
    /// The correction in radians for this period.
    virtual double correction(const ControlInput& input) = 0;
    /// Forgets all state (start of a walk).
    virtual void reset() = 0;
    /// "none", "pd", "svr" or "com".
    virtual std::string_view kind() const = 0;
};

/// No control: the designed gait alone.
class NoController final : public Controller {
public:
    double correction(const ControlInput&) override { return 0.0; }
    void reset() override {}
    std::string_view kind() const override { return "none"; }
};

} // namespace zmp::control
