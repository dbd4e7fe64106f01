#pragma once

#include "WalkReport.h"

#include <QObject>
#include <QString>

namespace zmp::app {

class ConsoleSession;

/// zmp-console --walk N [--exit-after-walk]: once the link is up, stands the robot and walks N
/// steps, as an operator pressing Walk would, while the window plots and the session records;
/// with exitAfterWalk, quits when the walk ends (or no robot answered within
/// connectTimeout_ms) and leaves the report for main() to print after the recording is closed.
/// For demonstrations, soak runs and the latency benchmark with the GUI (scripts/bench-walk).
class ScriptedWalk : public QObject {
    Q_OBJECT
public:
    ScriptedWalk(ConsoleSession& session, int steps, bool exitAfterWalk,
                 int connectTimeout_ms = 10000, QObject* parent = nullptr);
    /// Stops observing the session's samples (the session may outlive it).
    ~ScriptedWalk() override;

    const WalkReport& report() const { return report_; }

private:
    void finish();

    ConsoleSession& session_;
    WalkReport report_;
    bool exitAfterWalk_;
    bool connected_ = false;
    bool finishing_ = false;
};

} // namespace zmp::app
