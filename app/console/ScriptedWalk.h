#pragma once

#include "loop/WalkRun.h"

#include <QObject>

#include <memory>

namespace zmp::app {

class ConsoleSession;

/// zmp-console --walk N [--exit-after-walk]: the session's walk (ConsoleSession::startWalk, the
/// same loop::WalkRun as the Walk button's), started at once (it connects, stands the robot and
/// walks N steps, as an operator pressing Walk would, while the window plots and the session
/// records). With exitAfterWalk it quits the application with the outcome's exit status when
/// the walk ends, leaving the result for main() to print after the recording is closed. For
/// demonstrations, soak runs and the latency benchmark with the GUI (scripts/bench-walk).
class ScriptedWalk : public QObject {
    Q_OBJECT
public:
    /// `connectTimeout_ms`: with exitAfterWalk, NoRobot after this long without a robot.
    /// Throws std::logic_error when the session has a walk in progress already.
    ScriptedWalk(ConsoleSession& session, int steps, bool exitAfterWalk,
                 int connectTimeout_ms = 10000, QObject* parent = nullptr);

    const loop::WalkResult& report() const { return run_->result(); }
    const loop::WalkRun& run() const { return *run_; }

private:
    std::shared_ptr<loop::WalkRun> run_; ///< kept when the session has begun another walk
};

} // namespace zmp::app
