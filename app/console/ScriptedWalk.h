#pragma once

#include "loop/WalkRun.h"

#include <QObject>
#include <QString>

namespace zmp::app {

class ConsoleSession;

/// zmp-console --walk N [--exit-after-walk]: the session's loop::WalkRun, started at once (it
/// connects, stands the robot and walks N steps, as an operator pressing Walk would, while the
/// window plots and the session records). With exitAfterWalk (or once interrupted) it quits
/// the application with the outcome's exit status when the walk ends, leaving the result for
/// main() to print after the recording is closed. For demonstrations, soak runs and the latency
/// benchmark with the GUI (scripts/bench-walk).
class ScriptedWalk : public QObject {
    Q_OBJECT
public:
    /// `connectTimeout_ms`: with exitAfterWalk, NoRobot after this long without a robot.
    ScriptedWalk(ConsoleSession& session, int steps, bool exitAfterWalk,
                 int connectTimeout_ms = 10000, QObject* parent = nullptr);
    /// Stops observing the session's samples (the session may outlive it).
    ~ScriptedWalk() override;

    const loop::WalkResult& report() const { return run_.result(); }
    const loop::WalkRun& run() const { return run_; }
    /// SIGTERM and the like: the robot holds, the walk ends Interrupted, the application quits.
    void interrupt(const QString& why);

private:
    ConsoleSession& session_;
    loop::WalkRun run_;
    bool exitAfterWalk_;
    bool interrupted_ = false;
};

} // namespace zmp::app
