#include "ConnectionDocks.h"

#include "ConsoleSession.h"
#include "LetGoGuard.h"
#include "MainWindow.h"

#include "link/KeyFile.h"
#include "widgets/DisturbancePanel.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/SettingsStore.h"

#include <QDockWidget>

#include <utility>

namespace zmp::app {

namespace {

using Choice = widgets::ConnectionChoice;

const QString kSection = QStringLiteral("connection");

/// The settings' word for each kind (stable across versions: not the enum's number).
constexpr std::pair<ConnectionTarget::Kind, const char*> kKindNames[] = {
    {ConnectionTarget::Kind::Serial, "serial"},
    {ConnectionTarget::Kind::Tcp, "tcp"},
    {ConnectionTarget::Kind::Simulator, "simulator"},
};

/// What the link panel says of the target: where, and with which key or none.
QString described(const ConnectionTarget& t) {
    if (!t.key)
        return QObject::tr("%1 — no key: not authenticated").arg(t.describe());
    return QObject::tr("%1 — key %2 (%3)")
        .arg(t.describe(), link::fingerprint(*t.key),
             t.keyFile.isEmpty() ? QObject::tr("given") : t.keyFile);
}

} // namespace

void rememberTarget(const ConnectionTarget& t) {
    QString kind;
    for (const auto& [k, name] : kKindNames) {
        if (k == t.kind)
            kind = QString::fromLatin1(name);
    }
    widgets::SettingsStore::setSection(kSection, {{QStringLiteral("kind"), kind},
                                                  {QStringLiteral("port"), t.port},
                                                  {QStringLiteral("baud"), t.baud},
                                                  {QStringLiteral("host"), t.host},
                                                  {QStringLiteral("tcp_port"), t.tcpPort},
                                                  {QStringLiteral("key_file"), t.keyFile}});
}

void takeRememberedTarget(ConsoleOptions& options) {
    if (options.targetGiven || options.walkSteps > 0)
        return; // the command line's, or a scripted walk's: never one from another day
    const QVariantMap saved = widgets::SettingsStore::section(kSection);
    const QString kind = saved.value(QStringLiteral("kind")).toString();
    ConnectionTarget t = options.target;
    bool known = false;
    for (const auto& [k, name] : kKindNames) {
        if (kind == QLatin1String(name)) {
            t.kind = k;
            known = true;
        }
    }
    bool baudOk = false, portOk = false;
    const int baud = saved.value(QStringLiteral("baud")).toInt(&baudOk);
    const int tcpPort = saved.value(QStringLiteral("tcp_port")).toInt(&portOk);
    if (!known || !baudOk || baud < 50 || baud > 4'000'000 || !portOk || tcpPort < 0 ||
        tcpPort > 65535)
        return; // nothing kept, or not by this console: the default stays
    t.port = saved.value(QStringLiteral("port")).toString();
    t.baud = baud;
    t.host = saved.value(QStringLiteral("host")).toString();
    t.tcpPort = static_cast<quint16>(tcpPort);
    if (options.target.keyFile.isEmpty()) { // --key wins
        t.keyFile = saved.value(QStringLiteral("key_file")).toString();
        t.key.reset();
        if (!t.keyFile.isEmpty()) {
            try {
                t.key = link::readKeyFile(t.keyFile);
            } catch (const link::KeyFileError&) {
                options.connectAtStart = false; // never without the key it had: the panel says why
            }
        }
    }
    options.target = t;
}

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
    c.keyFile = target.keyFile;
    c.key = target.key;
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
    t.keyFile = choice.keyFile; // the panel's key or none: the command line's is not kept under it
    t.key = choice.key;
    return t;
}

ConnectionDocks::ConnectionDocks(ConsoleSession& session, widgets::LinkStatusPanel& linkPanel,
                                 MainWindow& window, QDockWidget& beside)
    : QObject(&window)
    , session_(session)
    , linkPanel_(linkPanel) {
    panel_ = new widgets::ConnectionPanel;
    panel_->setChoice(choiceFor(session.target())); // the command line's or the last one
    if (session.target().key == std::nullopt && !session.target().keyFile.isEmpty()) {
        panel_->explainKeyFile(); // a remembered key file that cannot be read: why not connected
    }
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
                rememberTarget(target);
                guard.requestSwitch([this, target] { session_.connectTo(target); });
            });
    connect(panel_, &widgets::ConnectionPanel::disconnectRequested, &guard,
            &LetGoGuard::requestDisconnect);
    loop::BalanceLoop* loop = session.loop();
    connect(loop, &loop::BalanceLoop::connectionChanged, panel_,
            &widgets::ConnectionPanel::showState);
    connect(loop, &loop::BalanceLoop::connectionChanged, this,
            [this](const link::ConnectionState& state) {
                if (state.phase == link::ConnectionState::Phase::Connected)
                    rememberTarget(session_.target()); // the command line's too, once it connects
            });
    connect(loop, &loop::BalanceLoop::connectionChanged, &linkPanel,
            &widgets::LinkStatusPanel::showConnection);
    connect(loop, &loop::BalanceLoop::figuresUpdated, &linkPanel,
            &widgets::LinkStatusPanel::setFigures);
    connect(&session, &ConsoleSession::targetChanged, &linkPanel,
            [this](const ConnectionTarget& t) { linkPanel_.setDescription(described(t)); });
    linkPanel.setDescription(described(session.target()));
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
