// zmpctl experiment table1: the paper's Table 1 (section IV) on the simulated robot
// (experiment::runTable1): walks at each swing time, α_e and H_e by eqs. 9-10, the H law's
// line (eq. 11) through them; the paper's values beside (docs/results.md).
#include "ExperimentOptions.h"

#include "experiment/Table1.h"

namespace zmp::cli {

namespace {

std::vector<double> swingTimesFrom(const CliParser& parser) {
    return parser.isSet("swing-times") ? experiment::parseSwingTimes(parser.value("swing-times"))
                                       : experiment::Table1Spec{}.swingTimes;
}

double stepLengthFrom(const CliParser& parser) {
    return numberOf(parser, experiment::kStepLengthLimit);
}

} // namespace

int runExperimentTable1(const QStringList& arguments) {
    ExperimentCommand command;
    command.name = QStringLiteral("table1");
    command.description =
        QStringLiteral("The paper's Table 1 on the simulated robot: walks at each swing time, "
                       "α_e and H_e (eqs. 9-10) from each walk's swing-phase ZMP, the H law (eq. "
                       "11) fitted through them; the paper's values beside. A progress line per "
                       "walk on stderr. Exit codes as zmpctl experiment table2's.");
    command.addOptions = [](CliParser& parser) {
        parser.addOption(
            {"swing-times", "Swing times T_s, comma-separated (default 1.8,2.4).", "list"});
        parser.addOption({"step-length", "Step length B (default 0.07 m).", "m"});
        parser.addOption({"controller", "svr (default, the paper's), pd or none.", "name"});
        parser.addOption({"reference",
                          "The reference tracked meanwhile: fixed (default), kurt, "
                          "shifted or proposed.",
                          "name"});
    };
    command.stepLengths = [](const CliParser& parser) {
        return std::vector<double>{stepLengthFrom(parser)};
    };
    command.needsSvr = [](const CliParser& parser) {
        return controllerFrom(parser) == "svr";
    };
    command.prepare = [](const CliParser& parser) {
        experiment::Table1Spec spec;
        spec.swingTimes = swingTimesFrom(parser);
        spec.stepLength_m = stepLengthFrom(parser);
        spec.controller = controllerFrom(parser).toStdString();
        spec.reference = parser
                             .choice("reference", experiment::kTable1ReferenceNames.front(),
                                     experiment::kTable1ReferenceNames)
                             .toStdString();
        return experiment::table1Body(spec);
    };
    return runExperimentCommand(arguments, command);
}

} // namespace zmp::cli
