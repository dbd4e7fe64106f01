// zmpctl experiment sweep: the proposed reference with a constant H walked on the simulated
// robot over a grid of α and H (experiment::runSweep), XN_RMS and NM_RMS per cell, the best
// cell, and with --output the heat map as PNG and SVG (docs/results.md, docs/cli.md).
#include "ExperimentOptions.h"

#include "experiment/Sweep.h"

namespace zmp::cli {

namespace {

experiment::SweepSpec specFrom(const CliParser& parser) {
    experiment::SweepSpec spec;
    if (!parser.isSet("alpha") || !parser.isSet(kConstantHOption)) {
        throw UsageError("--alpha FROM:TO:N and --h FROM:TO:N are both needed");
    }
    using namespace experiment;
    spec.alpha = parseGridOf(parser.value("alpha"), kAlphaGridLimit);
    spec.h = parseGridOf(parser.value(kConstantHOption), kHGridLimit);
    spec.stepLength_m = numberOf(parser, kStepLengthLimit);
    spec.swingTime_s = numberOf(parser, kSwingTimeLimit);
    spec.controller = controllerFrom(parser).toStdString();
    return spec;
}

} // namespace

int runExperimentSweep(const QStringList& arguments) {
    ExperimentCommand command;
    command.name = QStringLiteral("sweep");
    command.description = QStringLiteral(
        "Walks the proposed reference with a constant H over the grid of α and H on the "
        "simulated robot (lock-step, the walks spread over --workers): XN_RMS and NM_RMS "
        "(eqs. 12-13) per cell, the best cell (the lowest mean XN_RMS among the cells whose "
        "every walk walked; a fallen cell is never best), and with --output the heat map "
        "sweep-heatmap.png and .svg. Exit codes as zmpctl experiment table2's.");
    command.addOptions = [](CliParser& parser) {
        parser.addOption(
            {"alpha", "The grid's α: FROM:TO:N (each in [-1, 1], N 1-50).", "a0:a1:n"});
        parser.addOption(
            // --h, parsed under another name (-h is --help's): renameConstantH.
            {kConstantHOption, "--h: the grid's constant H: FROM:TO:N (each in [0, 1], N 1-50).",
             "h0:h1:n"});
        parser.addOption({"step-length", "Step length B (default 0.07 m).", "m"});
        parser.addOption({"swing-time", "Swing time T_s (default 2 s).", "s"});
        parser.addOption({"controller", "svr (default, the paper's), pd or none.", "name"});
    };
    command.stepLengths = [](const CliParser& parser) {
        return std::vector<double>{numberOf(parser, experiment::kStepLengthLimit)};
    };
    command.needsSvr = [](const CliParser& parser) {
        return controllerFrom(parser) == "svr";
    };
    command.prepare = [](const CliParser& parser) {
        const experiment::SweepSpec spec = specFrom(parser);
        return experiment::sweepBody(spec); // the heat map: writeExperimentFiles
    };
    return runExperimentCommand(arguments, command);
}

} // namespace zmp::cli
