#pragma once

#include "control/Controller.h"
#include "control/FeatureScaling.h"
#include "control/SvrFeatures.h"
#include "control/SvrModel.h"

#include <array>
#include <optional>

namespace zmp::control {

/// The paper's controller (section V): an SVR of two features, the ZMP error and its variation
/// (the paper's) or the CoM's error and its variation (SvrFeatures), in that order, in metres
/// and before scaling; with a scaling they go through it (svm-scale's rule) before the model,
/// and a scaled target is brought back. The model's output is the correction in radians.
/// Because the variation is per period, a model holds for the control period it was trained at.
class SvrController final : public Controller {
public:
    static constexpr int kFeatures = 2;

    /// Throws InputError when the model or the scaling uses features beyond the two above.
    SvrController(SvrModel model, std::optional<FeatureScaling> scaling, SvrFeatures features);

    double correction(const ControlInput& input) override;
    void reset() override {}
    std::string_view kind() const override { return "svr"; }

    /// The correction for the two feature values, in the model's order (svr predict).
    double correctionOf(const std::array<double, kFeatures>& features) const;

    const SvrModel& model() const { return model_; }
    const std::optional<FeatureScaling>& scaling() const { return scaling_; }
    SvrFeatures features() const { return features_; }

private:
    SvrModel model_;
    std::optional<FeatureScaling> scaling_;
    SvrFeatures features_;
};

} // namespace zmp::control
