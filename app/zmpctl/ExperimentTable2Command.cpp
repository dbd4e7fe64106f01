// zmpctl experiment table2: the paper's Table 2 (section VI) on the simulated robot
// (experiment::runTable2): the three references at both of the paper's gaits with the SVR, the
// PD, no controller and the CoM-state PD, each walk recorded; the paper's values beside
// (docs/results.md).
#include "ExperimentOptions.h"

#include "experiment/Table2.h"

namespace zmp::cli {

namespace {

QStringList controllersFrom(const CliParser& parser) {
    return parser.isSet("controllers") ? parser.value("controllers").split(',', Qt::SkipEmptyParts)
                                       : experiment::Table2Spec{}.controllers;
}

} // namespace

int runExperimentTable2(const QStringList& arguments) {
    ExperimentCommand command;
    command.name = QStringLiteral("table2");
    command.description = QStringLiteral(
        "The paper's Table 2 on the simulated robot: XN_RMS and NM_RMS (eqs. 12-13) of the "
        "fixed, Kurt's and the proposed references at 0.07 m / 2 s and 0.12 m / 2.9 s, with "
        "the SVR, the PD, no controller and the CoM-state PD; the paper's values beside. A "
        "progress line per walk on stderr. Exit codes: 0 every walk walked, else the first "
        "other walk's (3 fell, 4, 6, 7, 8), 130 interrupted, 2 usage, 5 a file error.");
    command.addOptions = [](CliParser& parser) {
        parser.addOption({"controllers",
                          "Controllers to walk with, comma-separated (default " +
                              experiment::Table2Spec{}.controllers.join(',') + ").",
                          "list"});
    };
    command.stepLengths = [](const CliParser&) {
        return experiment::table2StepLengths();
    };
    command.needsSvr = [](const CliParser& parser) {
        return controllersFrom(parser).contains("svr");
    };
    command.prepare = [](const CliParser& parser) {
        experiment::Table2Spec spec;
        spec.controllers = controllersFrom(parser);
        experiment::checkControllers(spec.controllers); // before anything is made
        return experiment::table2Body(spec);
    };
    return runExperimentCommand(arguments, command);
}

} // namespace zmp::cli
