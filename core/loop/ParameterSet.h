#pragma once

#include "loop/ParameterSpec.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace zmp::loop {

/// Thrown for an unknown parameter or a value outside its range; the message names both.
class ParameterError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// The list of parameters a loop understands, with their metadata.
class ParameterModel {
public:
    explicit ParameterModel(std::vector<ParameterSpec> specs);

    std::span<const ParameterSpec> specs() const { return specs_; }
    /// Index of `name`, or nullopt.
    std::optional<std::size_t> find(const std::string& name) const;
    /// Index of `name`; throws ParameterError naming it when unknown.
    std::size_t indexOf(const std::string& name) const;
    /// Throws ParameterError when `value` is not finite or outside the spec's range, or not a
    /// whole index of a choice.
    void check(std::size_t index, double value) const;
    /// The name chosen for the choice parameter `name` among `values` (one per spec, in spec
    /// order); throws ParameterError when `name` is unknown or not a choice.
    const std::string& choice(std::span<const double> values, const std::string& name) const;

private:
    std::vector<ParameterSpec> specs_;
};

/// One whole, versioned set of parameter values (one per spec of its model, in spec order).
/// Immutable once made: edits make a new set with the next version, so a reader holding a set
/// can never see a torn mix of two edits.
class ParameterSet {
public:
    /// The model's defaults, version 1.
    static ParameterSet defaults(std::shared_ptr<const ParameterModel> model);

    /// A copy with `name` set to `value` and the version incremented; throws ParameterError.
    ParameterSet with(const std::string& name, double value) const;
    /// A copy with a choice set by its name ("proposed"); throws ParameterError.
    ParameterSet withChoice(const std::string& name, const std::string& choice) const;
    /// A copy with every value replaced (one per spec, in spec order) and the version
    /// incremented: a preset, or the running set again; throws ParameterError naming the first
    /// value refused.
    ParameterSet withValues(std::vector<double> values) const;

    std::uint32_t version() const { return version_; }
    double value(const std::string& name) const;
    double value(std::size_t index) const { return values_.at(index); }
    /// The chosen name of a choice parameter.
    const std::string& choice(const std::string& name) const;
    std::span<const double> values() const { return values_; }
    const ParameterModel& model() const { return *model_; }
    const std::shared_ptr<const ParameterModel>& modelPtr() const { return model_; }

    /// Names of the parameters whose values differ from `other`'s (same model).
    std::vector<std::size_t> differences(const ParameterSet& other) const;
    /// name: value pairs as a JSON object, for session events and metadata.
    std::string toJson() const;

private:
    ParameterSet(std::shared_ptr<const ParameterModel> model, std::vector<double> values,
                 std::uint32_t version);

    std::shared_ptr<const ParameterModel> model_;
    std::vector<double> values_;
    std::uint32_t version_ = 1;
};

/// Values of `model`'s parameters as a JSON object, name: value (choices by name, numbers to
/// the last bit): ParameterSet::toJson and the values in force (ActiveParameters::toJson).
std::string parametersJson(const ParameterModel& model, std::span<const double> values);

/// The inverse of parametersJson: the values of a JSON object that names every parameter of
/// `model` once (but those added later, ParameterSpec::absentTakesDefault, which take their
/// default when absent), choices by name, numbers within their range. Throws ParameterError naming
/// what is wrong: not JSON, not an object, an unknown, missing or mistyped parameter, a value
/// refused.
std::vector<double> parametersFromJson(const ParameterModel& model, std::string_view json);

/// How sets travel between threads and through Qt signals.
using ParameterSetPtr = std::shared_ptr<const ParameterSet>;

} // namespace zmp::loop
