#include "ScriptedWalk.h"

#include "ConsoleSession.h"

#include <QCoreApplication>
#include <QTimer>

namespace zmp::app {

ScriptedWalk::ScriptedWalk(ConsoleSession& session, int steps, bool exitAfterWalk,
                           int connectTimeout_ms, QObject* parent)
    : QObject(parent)
    , session_(session)
    , report_(steps)
    , exitAfterWalk_(exitAfterWalk) {
    loop::BalanceLoop* loop = session.loop();
    // The loop lives on its own thread: these arrive queued, on the GUI thread.
    connect(loop, &loop::BalanceLoop::stateChanged, this,
            [this, steps](session::LoopState, session::LoopState to, const QString&) {
                if (to == session::LoopState::Connected && !connected_) {
                    connected_ = true;
                    session_.stand();
                    session_.walk(steps); // taken as soon as the standing posture is reached
                }
            });
    connect(loop, &loop::BalanceLoop::stepFinished, this,
            [this](int step, double xn, double nm, qulonglong samples) {
                report_.addStep(step, xn, nm, samples);
            });
    connect(loop, &loop::BalanceLoop::walkEnded, this, [this](const QString& how) {
        report_.setEnded(how);
        if (exitAfterWalk_) {
            // The last step's indexes come with the sample after it: let them arrive.
            QTimer::singleShot(200, this, &ScriptedWalk::finish);
        }
    });
    session.setSampleObserver([this](const session::LoopSample& s) { report_.addSample(s); });
    if (exitAfterWalk_) {
        QTimer::singleShot(connectTimeout_ms, this, [this] {
            if (!connected_) {
                report_.setEnded(QStringLiteral("no robot answered"));
                finish();
            }
        });
    }
}

ScriptedWalk::~ScriptedWalk() {
    session_.setSampleObserver({});
}

void ScriptedWalk::finish() {
    if (finishing_) {
        return;
    }
    finishing_ = true;
    const auto [link, drops] = session_.linkStatistics();
    report_.setLinkStatistics(link);
    report_.setRingDrops(drops);
    QCoreApplication::exit(report_.status());
}

} // namespace zmp::app
