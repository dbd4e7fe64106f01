#pragma once

class QLabel;
class QStatusBar;
class QString;

namespace zmp::widgets {
class EventLog;
class GaitSelector;
class LinkStatusPanel;
class MetricsTable;
class ParameterPanel;
class WalkControls;
class WalkSummary;
} // namespace zmp::widgets

namespace zmp::app {

class ConsoleSession;
class LetGoGuard;

/// The window's panels that show the session.
struct ConsolePanels {
    widgets::WalkControls* controls = nullptr;
    widgets::WalkSummary* walk = nullptr;
    widgets::GaitSelector* gait = nullptr;
    widgets::ParameterPanel* parameters = nullptr;
    widgets::LinkStatusPanel* link = nullptr;
    widgets::EventLog* events = nullptr;
    widgets::MetricsTable* metrics = nullptr;
    QLabel* linkState = nullptr;
    QStatusBar* status = nullptr;
};

/// Connects the session's loop, walk and gait to the panels and the panels' requests to the
/// session (Disconnect through the LetGoGuard, which asks first). Nothing else.
class SessionWiring {
public:
    static void connect(ConsoleSession& session, const ConsolePanels& panels, LetGoGuard& letGo);

private:
    static void connectLoop(ConsoleSession& session, const ConsolePanels& panels);
    static void connectWalk(ConsoleSession& session, const ConsolePanels& panels);
    static void connectGait(ConsoleSession& session, const ConsolePanels& panels);
};

/// A request the loop or the session refused: in the event log and the status bar.
void showRefusal(const ConsolePanels& panels, const QString& what, const QString& why);

} // namespace zmp::app
