#include "gait/ParameterCheck.h"

#include <cmath>
#include <cstdio>

namespace zmp::gait {
namespace {

std::string joinMessages(const std::vector<ParameterProblem>& problems) {
    std::string text;
    for (const ParameterProblem& p : problems) {
        if (!text.empty()) {
            text += "; ";
        }
        text += p.message;
    }
    return text;
}

} // namespace

ParameterError::ParameterError(std::vector<ParameterProblem> problems)
    : std::invalid_argument(joinMessages(problems))
    , problems_(std::move(problems)) {}

std::string withUnit(double value, std::string_view unit) {
    char number[32];
    std::snprintf(number, sizeof number, "%.10g", value);
    std::string text = number;
    if (!unit.empty()) {
        text += ' ';
        text += unit;
    }
    return text;
}

std::optional<ParameterProblem> checkRange(const ParameterRange& range, double value) {
    std::string message(range.label);
    if (!std::isfinite(value)) {
        message += " is not a finite number";
    } else if (value < range.min || value > range.max) {
        message += " = " + withUnit(value, range.unit) + " is out of range [" +
                   withUnit(range.min, {}) + ", " + withUnit(range.max, {}) + "]";
        if (!range.unit.empty()) {
            message += ' ';
            message += range.unit;
        }
    } else {
        return std::nullopt;
    }
    return ParameterProblem{ParameterProblem::Severity::Error, std::string(range.key),
                            std::move(message)};
}

std::vector<ParameterProblem> throwOnErrors(std::vector<ParameterProblem> problems) {
    std::vector<ParameterProblem> errors;
    std::vector<ParameterProblem> warnings;
    for (ParameterProblem& p : problems) {
        (p.severity == ParameterProblem::Severity::Error ? errors : warnings)
            .push_back(std::move(p));
    }
    if (!errors.empty()) {
        throw ParameterError(std::move(errors));
    }
    return warnings;
}

} // namespace zmp::gait
