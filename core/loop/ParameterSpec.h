#pragma once

#include <string>
#include <vector>

namespace zmp::loop {

/// When an edited parameter takes effect in the running loop.
enum class Effect {
    Immediate, ///< from the next control period on (gains, filter cutoff)
    NextStep,  ///< from the next step boundary on (anything that reshapes the reference or gait)
};

/// What the console knows about one tunable parameter: shared by the GUI's editors and zmpctl's
/// options, so both offer the same names, units, ranges and defaults.
struct ParameterSpec {
    std::string name;  ///< kebab-case; also zmpctl's option name (--step-length)
    std::string label; ///< for the GUI ("Step length")
    std::string unit;  ///< SI unit ("m", "s", "rad/m"), empty for dimensionless
    double min = 0;
    double max = 0;
    double defaultValue = 0;
    int decimals = 3;        ///< how many decimals an editor shows
    std::string description; ///< one sentence, with the paper's symbol and equation
    Effect effect = Effect::Immediate;
    /// For a choice: its names; the value is the index into this list.
    std::vector<std::string> choices;
    /// Added after files were written without it: a set read from such a file (a session's
    /// parameters, a preset) takes the default when the parameter is absent.
    bool absentTakesDefault = false;

    bool isChoice() const { return !choices.empty(); }
};

} // namespace zmp::loop
