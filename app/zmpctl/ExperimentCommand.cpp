// zmpctl experiment: the paper's experiments on the simulated robot, one subcommand each
// (docs/results.md): table1 (α_e, H_e, eq. 11), table2 (XN_RMS, NM_RMS by reference), sweep (α
// and H over a grid), figures (Figs. 3, 6, 10-12).
#include "Command.h"
#include "SubcommandTable.h"

namespace zmp::cli {

int runExperimentTable1(const QStringList& arguments);
int runExperimentTable2(const QStringList& arguments);
int runExperimentSweep(const QStringList& arguments);
int runExperimentFigures(const QStringList& arguments);

int runExperiment(const QStringList& arguments) {
    static constexpr Subcommand kSubs[] = {
        {"table1", "α_e and H_e at each swing time (eqs. 9-10), the H law (eq. 11)",
         &runExperimentTable1},
        {"table2", "XN_RMS and NM_RMS (eqs. 12-13) by reference, gait and controller",
         &runExperimentTable2},
        {"sweep", "XN_RMS and NM_RMS over a grid of α and constant H, the best cell, a heat map",
         &runExperimentSweep},
        {"figures", "Figs. 3, 6 and 10-12 as PNG, SVG and CSV", &runExperimentFigures},
    };
    return runSubcommand("experiment", kSubs, arguments);
}

} // namespace zmp::cli
