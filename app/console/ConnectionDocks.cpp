#include "ConnectionDocks.h"

#include "ConsoleSession.h"
#include "LetGoGuard.h"
#include "MainWindow.h"

#include "widgets/DisturbancePanel.h"
#include "widgets/LinkStatusPanel.h"

#include <QDockWidget>

#include <utility>

namespace zmp::app {

namespace {

using Choice = widgets::ConnectionChoice;

} // namespace

// The panel's kinds and the targets', in one place.
constexpr std::pair<ConnectionTarget::Kind, Choice::Kind> kKinds[] = {
    {ConnectionTarget::Kind::Serial, Choice::Kind::Serial},
    {ConnectionTarget::Kind::Tcp, Choice::Kind::Tcp},
    {ConnectionTarget::Kind::Simulator, Choice::Kind::Simulator},
};

Choice choiceFor(const ConnectionTarget& target) {
    Choice c;
    for (const auto& [targetKind, choiceKind] : kKinds) {
        if (targetKind == target.kind)
            c.kind = choiceKind;
    }
    c.port = target.port;
    c.baud = target.baud;
    c.host = target.host;
    c.tcpPort = target.tcpPort;
    return c;
}

ConnectionTarget targetFor(const Choice& choice, const ConnectionTarget& base) {
    ConnectionTarget t = base;
    for (const auto& [targetKind, choiceKind] : kKinds) {
        if (choiceKind == choice.kind)
            t.kind = targetKind;
    }
    t.port = choice.port;
    t.baud = choice.baud;
    t.host = choice.host;
    t.tcpPort = choice.tcpPort;
    return t;
}

ConnectionDocks::ConnectionDocks(ConsoleSession& session, widgets::LinkStatusPanel& linkPanel,
                                 MainWindow& window, QDockWidget& beside)
    : QObject(&window)
    , session_(session)
    , linkPanel_(linkPanel) {
    panel_ = new widgets::ConnectionPanel;
    panel_->setChoice(choiceFor(session.target())); // the command line's choice
    connectionDock_ = window.addDock(panel_, tr("Connection"), Qt::BottomDockWidgetArea);
    disturbances_ = new widgets::DisturbancePanel;
    disturbanceDock_ = window.addDock(disturbances_, tr("Disturbances (simulated robot)"),
                                      Qt::BottomDockWidgetArea);
    window.tabifyDockWidget(&beside, connectionDock_);
    window.tabifyDockWidget(connectionDock_, disturbanceDock_);
    connectionDock_->raise(); // what the operator does first

    // Both ask first while the robot is commanded (LetGoGuard), as the Robot menu's do.
    LetGoGuard& guard = window.letGo();
    connect(panel_, &widgets::ConnectionPanel::connectRequested, &guard,
            [this, &guard](const Choice& c) {
                const ConnectionTarget target = targetFor(c, session_.target());
                guard.requestSwitch([this, target] { session_.connectTo(target); });
            });
    connect(panel_, &widgets::ConnectionPanel::disconnectRequested, &guard,
            &LetGoGuard::requestDisconnect);
    loop::BalanceLoop* loop = session.loop();
    connect(loop, &loop::BalanceLoop::connectionChanged, panel_,
            &widgets::ConnectionPanel::showState);
    connect(loop, &loop::BalanceLoop::connectionChanged, &linkPanel,
            &widgets::LinkStatusPanel::showConnection);
    connect(loop, &loop::BalanceLoop::figuresUpdated, &linkPanel,
            &widgets::LinkStatusPanel::setFigures);
    connect(&session, &ConsoleSession::targetChanged, &linkPanel,
            [this](const ConnectionTarget& t) { linkPanel_.setDescription(t.describe()); });
    wireDisturbances();
}

void ConnectionDocks::wireDisturbances() {
    using widgets::DisturbancePanel;
    using Kind = sim::Disturbance::Kind;
    const auto send = [this](Kind kind, double value, double durationS) {
        sim::Disturbance d;
        d.kind = kind;
        d.value = value;
        d.durationS = durationS;
        session_.disturb(d);
    };
    connect(disturbances_, &DisturbancePanel::impulseRequested, this,
            [send](double ns) { send(Kind::Impulse, ns, 0); });
    connect(disturbances_, &DisturbancePanel::forceRequested, this,
            [send](double n, double s) { send(Kind::Force, n, s); });
    connect(disturbances_, &DisturbancePanel::sensorNoiseRequested, this,
            [send](double sigma) { send(Kind::SensorNoise, sigma, 0); });
    connect(disturbances_, &DisturbancePanel::linkDropRequested, this,
            [send](double s) { send(Kind::LinkDrop, 0, s); });
    connect(&session_, &ConsoleSession::disturbanceAvailabilityChanged, disturbances_,
            &DisturbancePanel::setUnavailable);
    disturbances_->setUnavailable(session_.disturbanceUnavailable());
}

} // namespace zmp::app
