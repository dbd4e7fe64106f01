#pragma once

#include "ConnectionTarget.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace zmp::app {

/// What the console was asked to do on its command line.
struct ConsoleOptions {
    bool showVersion = false;
    ConnectionTarget target; ///< the simulated robot unless --port or --tcp
    /// --simulate, --port or --tcp named the target (else the console may take the last one).
    bool targetGiven = false;
    bool connectAtStart = true;
    QString robotFile;  ///< empty: the paper's robot
    QString gaitFile;   ///< --gait-file: walk this gait cycle (empty: the designed gait)
    bool record = true; ///< every session is recorded unless --no-record
    QString recordPath; ///< --record: this file instead of one in the sessions folder
    int walkSteps =
        0; ///< --walk N: once connected, stand and walk N steps (0: wait for the operator)
    bool exitAfterWalk = false; ///< --exit-after-walk: quit when that walk ends, with a summary
    int loopPriority = 20;      ///< --loop-priority: SCHED_FIFO priority of the loop, 0: normal
    int watchdogMs = 0;         ///< --watchdog-ms: link loss after this silence (0: 3 periods)
    QString replayPath;         ///< --replay: replay this session; no robot, no recording
};

/// Parses zmp-console's command line (the arguments after the program's name) with the
/// programs' one parser (CliOptions.h): throws cli::UsageError naming the options for an
/// unknown, duplicated or contradictory one; nullopt when --help was printed.
std::optional<ConsoleOptions> parseConsoleOptions(const QStringList& arguments);

} // namespace zmp::app
