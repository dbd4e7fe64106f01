#pragma once

#include <QMainWindow>

class QLabel;

namespace zmp::widgets {
class EventLog;
class GaitSelector;
class LinkStatusPanel;
class LivePlots;
class ParameterPanel;
class WalkControls;
class WalkSummary;
} // namespace zmp::widgets

namespace zmp::app {

class ConsoleSession;
class RecentSessions;

/// The console's main window: the live plots in the middle, the walk controls and parameter
/// editors on the right, the link's health and the event log below. It only wires the session's
/// signals to the widgets and the widgets' requests to the session.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(ConsoleSession& session, QWidget* parent = nullptr);

public slots:
    void showAbout();

private:
    void createMenus();
    void createDocks();
    void connectSession();
    void connectWalk();
    void connectGait();
    /// A request the loop or the session refused: in the event log and the status bar.
    void showRefusal(const QString& what, const QString& why);

    ConsoleSession& session_;
    widgets::LivePlots* plots_ = nullptr;
    widgets::WalkControls* controls_ = nullptr;
    widgets::WalkSummary* walk_ = nullptr;
    widgets::GaitSelector* gait_ = nullptr;
    widgets::ParameterPanel* parameters_ = nullptr;
    widgets::LinkStatusPanel* link_ = nullptr;
    widgets::EventLog* events_ = nullptr;
    QLabel* linkState_ = nullptr;
    RecentSessions* recent_ = nullptr;
};

} // namespace zmp::app
