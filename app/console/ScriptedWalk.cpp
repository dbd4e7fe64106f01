#include "ScriptedWalk.h"

#include "ConsoleSession.h"

#include <QCoreApplication>

#include <stdexcept>

namespace zmp::app {

namespace {

loop::WalkRunSettings settingsFor(int steps, bool exitAfterWalk, int connectTimeout_ms) {
    loop::WalkRunSettings s;
    s.steps = steps;
    // Without --exit-after-walk an operator is there: the console waits for its robot.
    s.connectTimeout = std::chrono::milliseconds(exitAfterWalk ? connectTimeout_ms : 0);
    return s;
}

} // namespace

ScriptedWalk::ScriptedWalk(ConsoleSession& session, int steps, bool exitAfterWalk,
                           int connectTimeout_ms, QObject* parent)
    : QObject(parent)
    , run_(session.startWalk(settingsFor(steps, exitAfterWalk, connectTimeout_ms))) {
    if (!run_) {
        throw std::logic_error("zmp-console --walk: the session has a walk in progress already");
    }
    if (exitAfterWalk) {
        connect(run_.get(), &loop::WalkRun::finished, this,
                [this] { QCoreApplication::exit(run_->result().status()); });
    }
}

} // namespace zmp::app
