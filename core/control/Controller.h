#pragma once

#include <string_view>

namespace zmp::control {

/// What a controller sees in one control period (SI units).
struct ControlInput {
    double error_m = 0.0;       ///< e = X_ZMP - X_ZMP_ref
    double errorChange_m = 0.0; ///< Δe: e of this period minus e of the previous one
    double period_s = 0.0;      ///< the period's length, > 0
};

/// A balance controller (paper, section V): once per control period, the ZMP error and its
/// variation in, one angle correction out, before the output stage splits it between torso and
/// ankle. Implementations: NoController, PdController, SvrController.
class Controller {
public:
    virtual ~Controller() = default;
    /// The correction in radians for this period.
    virtual double correction(const ControlInput& input) = 0;
    /// Forgets all state (start of a walk).
    virtual void reset() = 0;
    /// "none", "pd" or "svr".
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
