// zmpctl experiment figures: the paper's figures as PNG and SVG (Qwt offscreen) with the CSV of
// their numbers: Fig. 3 and Fig. 6 from the references (core/gait), and from two table2-style
// walks (the proposed reference with the SVR at 0.07 m / 2 s and 0.12 m / 2.9 s) the
// equivalents of Figs. 10-12 (docs/results.md).
#include "ExperimentOptions.h"

#include "experiment/Table2.h"

namespace zmp::cli {

int runExperimentFigures(const QStringList& arguments) {
    ExperimentCommand command;
    command.name = QStringLiteral("figures");
    command.description = QStringLiteral(
        "The paper's figures as PNG and SVG (Qwt, offscreen) with the CSV of their numbers, in "
        "--output DIR (needed): Fig. 3 (the references and the CoM at the paper's values), Fig. "
        "6 (the proposed reference over swing times), and from two walks of the proposed "
        "reference with the SVR (0.07 m / 2 s, 0.12 m / 2.9 s; their sessions in DIR) the "
        "equivalents of Figs. 10-12: X_ZMP and X_ZMP_ref, the ankle, the designed and actual "
        "torso, the lateral angle. Exit codes as zmpctl experiment table2's.");
    command.addOptions = [](CliParser&) {
    };
    command.stepLengths = [](const CliParser&) {
        return experiment::table2StepLengths();
    };
    command.needsSvr = [](const CliParser&) {
        return true;
    };
    command.prepare = [](const CliParser& parser) {
        if (!parser.isSet("output")) {
            throw UsageError("--output DIR is needed: the folder the figures go to");
        }
        return experiment::figuresBody(); // the files: writeExperimentFiles
    };
    return runExperimentCommand(arguments, command);
}

} // namespace zmp::cli
