#include "control/SvrFeatures.h"

namespace zmp::control {

SvrFeatureNames featureNames(SvrFeatures features) {
    switch (features) {
    case SvrFeatures::ComError:
        return {"com_e_m", "com_de_m"};
    case SvrFeatures::ZmpError:
        break;
    }
    return {"e_m", "de_m"};
}

std::optional<SvrFeatures> featuresNamed(std::string_view error, std::string_view change) {
    for (const SvrFeatures f : {SvrFeatures::ZmpError, SvrFeatures::ComError}) {
        const SvrFeatureNames names = featureNames(f);
        if (names.error == error && names.change == change) {
            return f;
        }
    }
    return std::nullopt;
}

std::string_view toString(SvrFeatures features) {
    return features == SvrFeatures::ComError ? "com" : "zmp";
}

std::array<double, 2> featureValues(const ControlInput& input, SvrFeatures features) {
    if (features == SvrFeatures::ComError) {
        return {input.comError_m, input.comErrorChange_m};
    }
    return {input.error_m, input.errorChange_m};
}

} // namespace zmp::control
