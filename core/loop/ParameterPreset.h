#pragma once

#include "loop/ParameterSet.h"

#include <QString>

#include <stdexcept>
#include <vector>

namespace zmp::loop {

/// A parameter preset is a JSON file holding one whole parameter set, exactly as the recording
/// keeps one (ParameterSet::toJson: every parameter by name, choices by name, numbers to the
/// last bit; docs/session-format.md, parameter_sets), so a set copied out of a session is a
/// preset too.
namespace preset {

/// A preset file is never larger: what is read is bounded.
inline constexpr qint64 kMaxBytes = 64 * 1024;

/// Thrown when a preset cannot be written or read; the message names the file and why.
class PresetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Writes `set` to `path`, the whole file or nothing (an existing file stays as it was when
/// writing fails). Throws PresetError.
void save(const QString& path, const ParameterSet& set);

/// The values (in `model`'s order) of the preset at `path`. Throws PresetError "PATH: why" when
/// the file cannot be read, is larger than kMaxBytes, or parametersFromJson refuses it.
std::vector<double> load(const QString& path, const ParameterModel& model);

} // namespace preset
} // namespace zmp::loop
