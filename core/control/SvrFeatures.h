#pragma once

#include "control/Controller.h"

#include <array>
#include <optional>
#include <string_view>

namespace zmp::control {

/// What an SVR model reads. The paper's SVR reads the ZMP error and its change (section V);
/// one trained on the CoM-state teacher (the com controller, docs/controller.md) reads the
/// CoM's error and its change, which is what that teacher's correction is a function of (a
/// correction of the CoM's state is not a function of the ZMP's error, so an SVR of e and Δe
/// cannot learn it). Both in metres, the change over one control period.
enum class SvrFeatures { ZmpError, ComError };

/// The column names of the two features, as in training CSVs and the model's sidecar:
/// "e_m", "de_m" (ZMP) or "com_e_m", "com_de_m" (CoM).
struct SvrFeatureNames {
    std::string_view error;
    std::string_view change;
};
SvrFeatureNames featureNames(SvrFeatures features);

/// The features the names give, or nullopt when they are neither pair.
std::optional<SvrFeatures> featuresNamed(std::string_view error, std::string_view change);

/// "zmp" or "com": the word the command line and JSON use.
std::string_view toString(SvrFeatures features);

/// The two values of `input` that a model of `features` reads, in its order.
std::array<double, 2> featureValues(const ControlInput& input, SvrFeatures features);

} // namespace zmp::control
