#include "ScriptedWalk.h"

#include "ConsoleSession.h"

#include <QCoreApplication>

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
    , session_(session)
    , run_(session.loopThread(), settingsFor(steps, exitAfterWalk, connectTimeout_ms),
           [&session] { session.drain(); })
    , exitAfterWalk_(exitAfterWalk) {
    session.setSampleObserver([this](const session::LoopSample& s) { run_.addSample(s); });
    connect(&run_, &loop::WalkRun::finished, this, [this] {
        if (exitAfterWalk_ || interrupted_) {
            QCoreApplication::exit(run_.result().status());
        }
    });
    run_.start();
}

ScriptedWalk::~ScriptedWalk() {
    session_.setSampleObserver({});
}

void ScriptedWalk::interrupt(const QString& why) {
    interrupted_ = true;
    run_.interrupt(why);
}

} // namespace zmp::app
