#include "control/SvrController.h"

#include "control/Errors.h"

#include <string>

namespace zmp::control {

namespace {

std::string givenFeatures(SvrFeatures features) {
    const SvrFeatureNames names = featureNames(features);
    return "the controller gives 2 (" + std::string(names.error) + ", " +
           std::string(names.change) + ")";
}

} // namespace

SvrController::SvrController(SvrModel model, std::optional<FeatureScaling> scaling,
                             SvrFeatures features)
    : model_(std::move(model))
    , scaling_(std::move(scaling))
    , features_(features) {
    if (model_.dimension() > kFeatures) {
        throw InputError("svr: the model uses " + std::to_string(model_.dimension()) +
                         " features; " + givenFeatures(features_));
    }
    if (scaling_ && !scaling_->ranges().empty() && scaling_->ranges().back().index > kFeatures) {
        throw InputError("svr: the scaling covers feature " +
                         std::to_string(scaling_->ranges().back().index) + "; " +
                         givenFeatures(features_));
    }
}

double SvrController::correction(const ControlInput& input) {
    return correctionOf(featureValues(input, features_));
}

double SvrController::correctionOf(const std::array<double, kFeatures>& features) const {
    if (!scaling_) {
        return model_.predict(features);
    }
    std::array<double, kFeatures> scaled{};
    scaling_->apply(features, scaled);
    return scaling_->unscaleTarget(model_.predict(scaled));
}

} // namespace zmp::control
