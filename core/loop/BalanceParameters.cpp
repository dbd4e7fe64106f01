#include "loop/BalanceParameters.h"

namespace zmp::loop {

std::shared_ptr<const ParameterModel> makeBalanceParameterModel() {
    using E = Effect;
    // Anything that reshapes the reference or the gait waits for the next step boundary, so the
    // reference never jumps under a loaded foot; gains and filters act at once.
    std::vector<ParameterSpec> specs{
        {param::kReference,
         "Reference",
         "",
         0,
         3,
         3,
         0,
         "ZMP reference: fixed (foot centre), Kurt's (eq. 2), shifted (eqs. 4-5), proposed "
         "(eqs. 7-8).",
         E::NextStep,
         {"fixed", "kurt", "shifted", "proposed"}},
        {param::kAlpha,
         "α",
         "",
         -1,
         1,
         0.125,
         3,
         "Forward shift α of the reference, as a fraction of the step length (eqs. 4-8); the "
         "robot's α_e = 0.125 (Table 1).",
         E::NextStep,
         {}},
        {param::kHMode,
         "H from",
         "",
         0,
         1,
         0,
         0,
         "H(T_s) from the linear law (eq. 11) or a constant.",
         E::NextStep,
         {"law", "constant"}},
        {param::kH,
         "H",
         "",
         0,
         1,
         0.45,
         3,
         "Constant amplitude H of the proposed reference (eqs. 7-8), when H is constant.",
         E::NextStep,
         {}},
        {param::kHSlope,
         "H slope",
         "1/s",
         -10,
         10,
         -0.13,
         3,
         "Slope of the law H(T_s) = slope·T_s + intercept, clamped to [0, 1] (eq. 11).",
         E::NextStep,
         {}},
        {param::kHIntercept,
         "H intercept",
         "",
         -10,
         10,
         0.71,
         3,
         "Intercept of the law H(T_s) (eq. 11).",
         E::NextStep,
         {}},
        {param::kStepLength,
         "Step length",
         "m",
         0,
         0.15,
         0.07,
         3,
         "Step length B of the gait and the reference (Fig. 3, Table 2).",
         E::NextStep,
         {}},
        {param::kSwingTime,
         "Swing time",
         "s",
         0.5,
         10,
         2,
         2,
         "Swing (single support) time T_s of one step (Table 1).",
         E::NextStep,
         {}},
        {param::kDsp,
         "DSP",
         "",
         4,
         200,
         20,
         1,
         "Double support parameter of eq. 2: double support lasts 2·T0/DSP of the step time T0.",
         E::NextStep,
         {}},
        {param::kOmega,
         "ω_n",
         "rad/s",
         1,
         20,
         6.02,
         2,
         "LIPM natural frequency sqrt(g/z_c) of the CoM reference (eq. 2).",
         E::NextStep,
         {}},
        {param::kController,
         "Controller",
         "",
         0,
         3,
         1,
         0,
         "Balance controller: SVR (the paper's), PD (its teacher), none, or the CoM-state PD "
         "(feedback of the CoM's error, eq. 1; not the paper's: docs/controller.md).",
         E::Immediate,
         {"svr", "pd", "none", "com"}}, // appended only: a choice's index is its value
        {param::kKp,
         "K_p",
         "rad/m",
         0,
         50,
         0.5,
         2,
         "PD controller: proportional gain from ZMP error to angle correction.",
         E::Immediate,
         {}},
        {param::kKd,
         "K_d",
         "rad·s/m",
         0,
         5,
         0.02,
         3,
         "PD controller: derivative gain on the ZMP error's rate.",
         E::Immediate,
         {}},
        {param::kKc,
         "K_c",
         "rad/m",
         0,
         15,
         3,
         2,
         "CoM-state PD: gain from the CoM's error x_com − x_com_ref (eq. 1) to angle correction.",
         E::Immediate,
         {}},
        {param::kKv,
         "K_v",
         "rad·s/m",
         0,
         5,
         1,
         2,
         "CoM-state PD: gain on the CoM error's rate (filtered, 45 ms).",
         E::Immediate,
         {}},
        {param::kFilterCutoff,
         "Filter cutoff",
         "Hz",
         0.5,
         45,
         5,
         1,
         "Cutoff of the second-order Butterworth low-pass on the force sensors (section V).",
         E::Immediate,
         {}},
    };
    // Added after sessions and presets were written without them; such a file never chose
    // "com", so they are not in use there and their defaults change nothing it did.
    for (ParameterSpec& spec : specs) {
        spec.absentTakesDefault = spec.name == param::kKc || spec.name == param::kKv;
    }
    return std::make_shared<const ParameterModel>(std::move(specs));
}

bool isControllerParameter(const std::string& name) {
    return name == param::kController || name == param::kKp || name == param::kKd ||
           name == param::kKc || name == param::kKv || name == param::kFilterCutoff;
}

std::vector<bool> parametersInUse(const ParameterModel& model, std::span<const double> values) {
    const auto chosen = [&](const char* name) -> const std::string& {
        return model.choice(values, name);
    };
    const std::string& reference = chosen(param::kReference);
    const bool proposed = reference == "proposed";
    const bool shifted = proposed || reference == "shifted"; // fixed and Kurt's have α = 0
    const bool constantH = chosen(param::kHMode) == "constant";
    const bool pd = chosen(param::kController) == "pd";
    const bool com = chosen(param::kController) == "com";
    std::vector<bool> inUse(model.specs().size(), true);
    const auto set = [&](const char* name, bool used) {
        inUse[model.indexOf(name)] = used;
    };
    set(param::kAlpha, shifted);
    set(param::kHMode, proposed);
    set(param::kH, proposed && constantH);
    set(param::kHSlope, proposed && !constantH);
    set(param::kHIntercept, proposed && !constantH);
    set(param::kKp, pd);
    set(param::kKd, pd);
    set(param::kKc, com);
    set(param::kKv, com);
    return inUse;
}

} // namespace zmp::loop
