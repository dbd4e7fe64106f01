#pragma once
// --gait designed|human and --gait-file FILE: which gait a walk walks (docs/cli.md).

#include "CliOptions.h"

#include "loop/GaitFile.h"
#include "robot/RobotDescription.h"

#include <span>

namespace zmp::cli {

/// Adds --gait and --gait-file to `parser`.
void addGaitOptions(CliParser& parser);

/// The gait the options ask for (`defaultGait` without --gait), checked against every step length
/// in `stepLengths` before anything connects: an empty cycle for the designed gait; the file's
/// cycle on the designed CoM path for --gait-file; the human gait (gait::HumanGait) for --gait
/// human, with
/// --gait-file's cycle or the shipped one (resources/gait/human-like-cycle.csv). Throws
/// UsageError (a refused gait or step) or IoFailure (a file that cannot be read).
loop::GaitFile gaitFrom(const CliParser& parser, const robot::RobotDescription& robot,
                        std::span<const double> stepLengths,
                        const QString& defaultGait = QStringLiteral("designed"));

} // namespace zmp::cli
