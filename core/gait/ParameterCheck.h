#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace zmp::gait {

/// A parameter's key (the name zmpctl gives its option), what it is, and its allowed range.
struct ParameterRange {
    std::string_view key;   ///< e.g. "step-length"
    std::string_view label; ///< e.g. "step length B"
    double min;
    double max;
    std::string_view unit; ///< SI unit, empty for a pure number
};

/// Something wrong (an error: the value is refused) or doubtful (a warning: it is used).
struct ParameterProblem {
    enum class Severity { Error, Warning };
    Severity severity;
    std::string parameter; ///< the ParameterRange key of the parameter concerned
    std::string message;   ///< names the parameter, its value and, for a range, the range
};

/// Thrown when parameters are refused; what() lists every error, problems() has them apart.
class ParameterError : public std::invalid_argument {
public:
    explicit ParameterError(std::vector<ParameterProblem> problems);
    const std::vector<ParameterProblem>& problems() const { return problems_; }

private:
    std::vector<ParameterProblem> problems_;
};

/// The error for `value` if it is not finite or lies outside [range.min, range.max].
std::optional<ParameterProblem> checkRange(const ParameterRange& range, double value);

/// Throws ParameterError with every Error among `problems`; returns the warnings.
std::vector<ParameterProblem> throwOnErrors(std::vector<ParameterProblem> problems);

/// "0.07 m", "20": a value with its unit, for messages.
std::string withUnit(double value, std::string_view unit);

} // namespace zmp::gait
