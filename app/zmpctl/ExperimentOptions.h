#pragma once
// What every zmpctl experiment command shares (docs/cli.md): the options every experiment takes
// and the setup they make, progress on stderr, Ctrl-C, the errors' exit codes, the result
// printed as a table or one JSON object. The experiments themselves are core's
// (core/experiment), the console's too.

#include "CliOptions.h"

#include "experiment/Experiment.h"
#include "experiment/ExperimentLimits.h"
#include "experiment/ExperimentReport.h"

#include <QJsonObject>

#include <functional>
#include <string>
#include <vector>

namespace zmp::cli {

/// What an experiment's run gives back to print (core's, the console's too).
using ExperimentOutput = experiment::ExperimentReport;

struct ExperimentCommand {
    QString name; ///< "table1"
    QString description;
    /// Adds the command's own options.
    std::function<void(CliParser&)> addOptions;
    /// Reads them (UsageError before anything walks or is made) and returns the run.
    std::function<experiment::ExperimentBody(const CliParser&)> prepare;
    /// The step lengths the gait is checked against.
    std::function<std::vector<double>(const CliParser&)> stepLengths;
    /// Whether the SVR model is loaded (the default one or --model).
    std::function<bool(const CliParser&)> needsSvr;
};

/// Parses `arguments` (the subcommand first), runs the experiment, writes its files (the heat
/// map, the figures: widgets::writeExperimentFiles) into the sessions' folder when kept, prints it;
/// the exit status (Experiment::status(): 0, the first failed walk's code, 130 interrupted). Throws
/// UsageError and IoFailure for main() to report.
int runExperimentCommand(const QStringList& arguments, const ExperimentCommand& command);

/// The option of `limit` as a number in its range; its default when not given.
double numberOf(const CliParser& parser, const experiment::NumberLimit& limit);

/// --controller svr|pd|none (default svr), the same words for every experiment.
QString controllerFrom(const CliParser& parser);

} // namespace zmp::cli
