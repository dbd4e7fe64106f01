#pragma once

#include "gait/GaitCycle.h"

#include <QString>

#include <memory>
#include <string>

namespace zmp::loop {

/// A gait cycle read from its file, with what identifies the file in a session's record.
struct GaitFile {
    std::shared_ptr<const gait::GaitCycle> cycle;
    std::string path;
    std::string sha256; ///< of the file's bytes, lower-case hex
    /// Walked as gait::HumanGait (the pattern's own body motion), not gait::RecordedGait on the
    /// designed CoM path.
    bool human = false;

    /// "FILE (sha256 HEX)", for events and metadata.
    std::string label() const;
};

/// Reads and parses a gait file (docs/gait.md, "Gait from file"). Throws gait::GaitFileIoError
/// when it cannot be read, gait::GaitFileError when it is malformed.
GaitFile loadGaitFile(const QString& path);

} // namespace zmp::loop
