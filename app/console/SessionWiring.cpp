#include "SessionWiring.h"

#include "ConsoleSession.h"
#include "LetGoGuard.h"

#include "loop/LoopStateMachine.h"
#include "widgets/EventLog.h"
#include "widgets/GaitSelector.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/MetricsTable.h"
#include "widgets/ParameterPanel.h"
#include "widgets/WalkControls.h"
#include "widgets/WalkSummary.h"

#include <QLabel>
#include <QStatusBar>

namespace zmp::app {

namespace {
/// The status bar's message while the robot holds: "Holding: " and why.
QString holdingPrefix() {
    return QObject::tr("Holding: ");
}
} // namespace

void showRefusal(const ConsolePanels& p, const QString& what, const QString& why) {
    p.events->addText(QStringLiteral("refused"), what + QStringLiteral(": ") + why);
    p.status->showMessage(QObject::tr("Refused: %1: %2").arg(what, why));
}

void SessionWiring::connect(ConsoleSession& session, const ConsolePanels& p, LetGoGuard& letGo) {
    using widgets::WalkControls;
    auto* c = p.controls;
    QObject::connect(c, &WalkControls::connectRequested, &session, &ConsoleSession::connectLink);
    QObject::connect(c, &WalkControls::disconnectRequested, &letGo, &LetGoGuard::requestDisconnect);
    QObject::connect(c, &WalkControls::standRequested, &session, &ConsoleSession::stand);
    QObject::connect(c, &WalkControls::walkRequested, &session, &ConsoleSession::walk);
    QObject::connect(c, &WalkControls::stopRequested, &session, &ConsoleSession::stop);
    QObject::connect(c, &WalkControls::emergencyStopRequested, &session,
                     &ConsoleSession::emergencyStop);
    QObject::connect(c, &WalkControls::resumeRequested, &session, &ConsoleSession::resume);
    QObject::connect(p.parameters, &widgets::ParameterPanel::edited, &session,
                     &ConsoleSession::publish);
    QObject::connect(p.parameters, &widgets::ParameterPanel::svrChosen, &session,
                     &ConsoleSession::useSvr);
    connectLoop(session, p);
    connectWalk(session, p);
    connectGait(session, p);
}

void SessionWiring::connectLoop(ConsoleSession& session, const ConsolePanels& p) {
    loop::BalanceLoop* loop = session.loop();
    QObject::connect(loop, &loop::BalanceLoop::stateChanged, p.controls,
                     [p](session::LoopState from, session::LoopState to, const QString& reason) {
                         p.controls->setState(to, reason);
                         p.gait->setState(to);
                         p.linkState->setText(QString::fromLatin1(loop::toString(to)));
                         const QString holding = holdingPrefix();
                         if (to == session::LoopState::Holding) {
                             // Whose hold and why (the operator's, a fall, the robot's own
                             // watchdog).
                             p.status->showMessage(holding + reason);
                         } else if (from == session::LoopState::Holding &&
                                    p.status->currentMessage().startsWith(holding)) {
                             p.status->clearMessage(); // the hold is over: never left saying so
                         }
                     });
    QObject::connect(loop, &loop::BalanceLoop::connectionChanged, p.controls,
                     [p](const link::ConnectionState& state) {
                         p.controls->showConnection(state);
                         // The status bar's "Holding: why" says the same as the Walk panel.
                         const QString holding = holdingPrefix();
                         if (p.controls->state() == session::LoopState::Holding &&
                             p.status->currentMessage().startsWith(holding))
                             p.status->showMessage(holding + p.controls->reasonShown());
                     });
    QObject::connect(loop, &loop::BalanceLoop::eventOccurred, p.events,
                     &widgets::EventLog::addEvent);
    QObject::connect(loop, &loop::BalanceLoop::refused, p.events,
                     [p](const QString& what, const QString& why) { showRefusal(p, what, why); });
    QObject::connect(loop, &loop::BalanceLoop::statisticsUpdated, p.link,
                     &widgets::LinkStatusPanel::setStatistics);
    QObject::connect(loop, &loop::BalanceLoop::parametersApplied, p.parameters,
                     &widgets::ParameterPanel::setAppliedVersion);
    QObject::connect(loop, &loop::BalanceLoop::stepFinished, p.events,
                     &widgets::EventLog::addStepIndexes);
}

void SessionWiring::connectWalk(ConsoleSession& session, const ConsolePanels& p) {
    // The walk is the session's loop::WalkRun (the button's and --walk's alike): its start, its
    // steps as they end, and its typed outcome with the result from WalkRun::finished.
    QObject::connect(&session, &ConsoleSession::walkStarted, p.walk,
                     &widgets::WalkSummary::showStarted);
    QObject::connect(session.loop(), &loop::BalanceLoop::stepFinished, p.walk,
                     &widgets::WalkSummary::showStepEnded);
    QObject::connect(&session, &ConsoleSession::walkStarted, p.metrics,
                     &widgets::MetricsTable::beginWalk);
    QObject::connect(session.loop(), &loop::BalanceLoop::stepFinished, p.metrics,
                     &widgets::MetricsTable::addStep);
    QObject::connect(
        &session, &ConsoleSession::walkFinished, p.walk, [p](const loop::WalkResult& r) {
            p.walk->showResult(r);
            const QString line = p.walk->text().replace(QLatin1Char('\n'), QStringLiteral(" — "));
            p.events->addText(QStringLiteral("walk"), line);
            p.status->showMessage(line);
        });
    QObject::connect(&session, &ConsoleSession::walkRefused, p.walk,
                     [p](const QString& why) { showRefusal(p, QStringLiteral("walk"), why); });
}

void SessionWiring::connectGait(ConsoleSession& session, const ConsolePanels& p) {
    p.gait->setGaitInUse(session.gaitDescription());
    QObject::connect(session.loop(), &loop::BalanceLoop::gaitChanged, p.gait,
                     &widgets::GaitSelector::setGaitInUse);
    QObject::connect(p.gait, &widgets::GaitSelector::designedRequested, &session,
                     [&session] { session.chooseGait({}); });
    QObject::connect(p.gait, &widgets::GaitSelector::fileRequested, &session,
                     &ConsoleSession::chooseGait);
    QObject::connect(
        &session, &ConsoleSession::gaitFileRefused, p.gait,
        [p](const QString&, const QString& why) { showRefusal(p, QStringLiteral("gait"), why); });
}

} // namespace zmp::app
