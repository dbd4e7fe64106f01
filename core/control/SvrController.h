#pragma once

#include "control/Controller.h"
#include "control/FeatureScaling.h"
#include "control/SvrModel.h"

#include <optional>

namespace zmp::control {

/// The paper's controller (section V): an SVR of the ZMP error and its variation.
/// Features, in this order: 1 = e in metres, 2 = Δe in metres (over one control period), both
/// before scaling; with a scaling they go through it (svm-scale's rule) before the model, and a
/// scaled target is brought back. The model's output is the correction in radians.
/// Because Δe is per period, a model holds for the control period it was trained at.
class SvrController final : public Controller {
public:
    static constexpr int kFeatures = 2;

    /// Throws InputError when the model or the scaling uses features beyond the two above.
    SvrController(SvrModel model, std::optional<FeatureScaling> scaling);

    double correction(const ControlInput& input) override;
    void reset() override {}
    std::string_view kind() const override { return "svr"; }

    const SvrModel& model() const { return model_; }
    const std::optional<FeatureScaling>& scaling() const { return scaling_; }

private:
    SvrModel model_;
    std::optional<FeatureScaling> scaling_;
};

} // namespace zmp::control
