#include "Command.h"

#include <array>

namespace zmp::cli {

int runInfo(const QStringList& arguments);
int runWalk(const QStringList& arguments);
int runReference(const QStringList& arguments);
int runEstimate(const QStringList& arguments);
int runHlaw(const QStringList& arguments);
int runFilter(const QStringList& arguments);
int runCop(const QStringList& arguments);
int runSession(const QStringList& arguments);
int runSvr(const QStringList& arguments);
int runExperiment(const QStringList& arguments);
int runKey(const QStringList& arguments);

std::span<const Command> commands() {
    static const std::array table{
        Command{"info", "Versions of zmpctl and of the libraries it runs on.", &runInfo},
        Command{"reference", "X_ZMP and X_CoM references (fixed, kurt, shifted, proposed) as CSV.",
                &runReference},
        Command{"estimate", "alpha_e and H_e (eqs. 9-10) from a walk's swing-phase ZMP.",
                &runEstimate},
        Command{"hlaw", "The H law's line fitted to measured (T_s, H_e) points.", &runHlaw},
        Command{"filter", "Butterworth low-pass of the columns of a CSV table.", &runFilter},
        Command{"cop", "Foot forces and centres of pressure from raw force-sensor readings.",
                &runCop},
        Command{"walk", "Stand the robot up, walk N steps, report XN_RMS, NM_RMS, link, latency.",
                &runWalk},
        Command{"session", "A recorded session: info, export (CSV), metrics (eqs. 12-13).",
                &runSession},
        Command{"svr", "SVR controller models: train, predict, info.", &runSvr},
        Command{"experiment", "The paper's experiments on the simulated robot: table1, table2.",
                &runExperiment},
        Command{"key", "Link keys: new NAME (0600, in the config folder), list.", &runKey},
    };
    return table;
}

} // namespace zmp::cli
