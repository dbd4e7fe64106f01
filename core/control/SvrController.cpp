#include "control/SvrController.h"

#include "control/Errors.h"

#include <array>
#include <string>

namespace zmp::control {

SvrController::SvrController(SvrModel model, std::optional<FeatureScaling> scaling)
    : model_(std::move(model))
    , scaling_(std::move(scaling)) {
    if (model_.dimension() > kFeatures) {
        throw InputError("svr: the model uses " + std::to_string(model_.dimension()) +
                         " features; the controller gives 2 (e_m, de_m)");
    }
    if (scaling_ && !scaling_->ranges().empty() && scaling_->ranges().back().index > kFeatures) {
        throw InputError("svr: the scaling covers feature " +
                         std::to_string(scaling_->ranges().back().index) +
                         "; the controller gives 2 (e_m, de_m)");
    }
}

double SvrController::correction(const ControlInput& input) {
    std::array<double, kFeatures> features{input.error_m, input.errorChange_m};
    if (!scaling_) {
        return model_.predict(features);
    }
    std::array<double, kFeatures> scaled{};
    scaling_->apply(features, scaled);
    return scaling_->unscaleTarget(model_.predict(scaled));
}

} // namespace zmp::control
