#pragma once
// zmp-avr-board's command line (docs/avr.md): the firmware's ELF, the key it is programmed
// with, the pseudo-terminal's link, the pacing and the twin's seed.

#include "sim/SimConfig.h"
#include "sim/avr/AvrBoardRig.h"

#include "link/Authenticator.h"

#include <QStringList>

#include <filesystem>
#include <optional>

namespace zmp::avrboard {

struct AvrBoardOptions {
    std::filesystem::path firmware;
    std::optional<link::LinkKey> key;
    std::filesystem::path link;
    sim::avr::RigConfig rig;
    sim::SimulatedRobotConfig twin;
};

/// Parses the arguments (without the program's name); `programDir` is where the firmware is
/// looked for when --firmware is not given. Throws cli::UsageError for a bad command line,
/// cli::IoFailure for a firmware or key file that cannot be read; nullopt when --help was
/// printed.
std::optional<AvrBoardOptions> parseAvrBoardOptions(const QStringList& arguments,
                                                    const std::filesystem::path& programDir);

} // namespace zmp::avrboard
