#pragma once
// What every zmpctl experiment command shares (docs/cli.md): the options every experiment takes
// and the setup they make, progress on stderr, Ctrl-C, the errors' exit codes, the result
// printed as a table or one JSON object. The experiments themselves are core's
// (core/experiment), the console's too.

#include "CliOptions.h"

#include "experiment/Experiment.h"
#include "experiment/TextTable.h"

#include <QJsonObject>

#include <functional>
#include <string>
#include <vector>

namespace zmp::cli {

/// What an experiment's run gives back to print.
struct ExperimentOutput {
    QJsonObject json; ///< the experiment's members, after the header's
    experiment::TextTable table;
    /// A file the run could not write (a figure, the heat map): said on stderr after the
    /// table, exit 5 unless a walk's status comes first.
    std::string fileError;
};

struct ExperimentCommand {
    QString name; ///< "table1"
    QString description;
    /// Adds the command's own options.
    std::function<void(CliParser&)> addOptions;
    /// Reads them (UsageError before anything walks or is made) and returns the run.
    std::function<std::function<ExperimentOutput(experiment::Experiment&)>(const CliParser&)>
        prepare;
    /// The step lengths the gait is checked against.
    std::function<std::vector<double>(const CliParser&)> stepLengths;
    /// Whether the SVR model is loaded (the default one or --model).
    std::function<bool(const CliParser&)> needsSvr;
};

/// Parses `arguments` (the subcommand first), runs the experiment, prints it; the exit status
/// (Experiment::status(): 0, the first failed walk's code, 130 interrupted). Throws UsageError
/// and IoFailure for main() to report.
int runExperimentCommand(const QStringList& arguments, const ExperimentCommand& command);

/// --controller svr|pd|none (default svr), the same words for every experiment.
QString controllerFrom(const CliParser& parser);

} // namespace zmp::cli
