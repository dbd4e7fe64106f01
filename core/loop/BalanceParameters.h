#pragma once

#include "loop/ParameterSet.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace zmp::loop {

/// The parameters an operator tunes while the robot walks (the GUI's editors and zmpctl walk's
/// options): the reference and its α and H, the gait's step length and swing time, the
/// controller and its filter. Defaults are the paper's robot (Table 1, eq. 11, Fig. 3).
std::shared_ptr<const ParameterModel> makeBalanceParameterModel();

/// For each parameter of `model` (makeBalanceParameterModel's), whether it takes part with these
/// `values`: α only in the shifted and proposed references (eqs. 4-8), the H mode only in the
/// proposed one, then the constant H or the law's slope and intercept (eq. 11) by that mode,
/// K_p and K_d only for the PD controller, K_c and K_v only for the CoM-state one. The rest
/// always does.
std::vector<bool> parametersInUse(const ParameterModel& model, std::span<const double> values);

/// Names, so that callers do not spell them twice.
namespace param {
inline constexpr const char* kReference = "reference";
inline constexpr const char* kAlpha = "alpha";
inline constexpr const char* kHMode = "h-mode";
inline constexpr const char* kH = "h";
inline constexpr const char* kHSlope = "h-slope";
inline constexpr const char* kHIntercept = "h-intercept";
inline constexpr const char* kStepLength = "step-length";
inline constexpr const char* kSwingTime = "swing-time";
inline constexpr const char* kDsp = "dsp";
inline constexpr const char* kOmega = "omega";
inline constexpr const char* kController = "controller";
inline constexpr const char* kKp = "kp";
inline constexpr const char* kKd = "kd";
inline constexpr const char* kKc = "kc";
inline constexpr const char* kKv = "kv";
inline constexpr const char* kFilterCutoff = "filter-cutoff";
} // namespace param

/// Whether `name` is one of the controller's parameters (the choice, its gains, the force
/// filter), which the console shows with the SVR model; the rest shape the reference and gait.
bool isControllerParameter(const std::string& name);

} // namespace zmp::loop
