#pragma once

#include "ConnectionTarget.h"
#include "ConsoleOptions.h"

#include "widgets/ConnectionPanel.h"

#include <QObject>

class QDockWidget;

namespace zmp::widgets {
class DisturbancePanel;
class LinkStatusPanel;
} // namespace zmp::widgets

namespace zmp::app {

class ConsoleSession;
class MainWindow;

/// The panel's fields for a target (the command line preselects the panel) and back; the
/// simulator's pacing, seed and scripted disturbances are not the panel's: they come from
/// `base` (the session's target).
widgets::ConnectionChoice choiceFor(const ConnectionTarget& target);
ConnectionTarget targetFor(const widgets::ConnectionChoice& choice, const ConnectionTarget& base);

/// The last connection (SettingsStore's "connection": the kind, port, baud rate, TCP address
/// and the key file's path, never the key), kept when the window asks to connect and whenever
/// a target connects.
void rememberTarget(const ConnectionTarget& target);
/// When the command line named no target (`options.targetGiven`) and scripts no walk, the
/// remembered one is the session's; a --key given wins over the remembered key file. A
/// remembered key file that cannot be read is kept as the choice, with no key, and the console
/// does not connect at start (the connection panel says why). Nothing remembered: unchanged.
void takeRememberedTarget(ConsoleOptions& options);

/// The connection panel and the disturbance panel as docks, wired to the session: connecting
/// from the window, the state with its reason, the link panel's latency and the robot's own
/// state, disturbances for the built-in simulated robot: two docks of the window (its addDock),
/// tabbed with `beside` (the link's dock: a third column would not fit a 1280-pixel screen).
class ConnectionDocks : public QObject {
    Q_OBJECT
public:
    ConnectionDocks(ConsoleSession& session, widgets::LinkStatusPanel& linkPanel,
                    MainWindow& window, QDockWidget& beside);

    QDockWidget* connectionDock() const { return connectionDock_; }
    QDockWidget* disturbanceDock() const { return disturbanceDock_; }
    widgets::ConnectionPanel* connectionPanel() const { return panel_; }
    widgets::DisturbancePanel* disturbancePanel() const { return disturbances_; }

private:
    void wireDisturbances();

    ConsoleSession& session_;
    widgets::LinkStatusPanel& linkPanel_;
    widgets::ConnectionPanel* panel_ = nullptr;
    widgets::DisturbancePanel* disturbances_ = nullptr;
    QDockWidget* connectionDock_ = nullptr;
    QDockWidget* disturbanceDock_ = nullptr;
};

} // namespace zmp::app
