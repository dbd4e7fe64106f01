#pragma once

#include "SessionWiring.h"

#include <QMainWindow>

namespace zmp::widgets {
class LivePlots;
} // namespace zmp::widgets

namespace zmp::app {

class ConsoleSession;
class LetGoGuard;
class WindowMenus;
class RecentSessions;
class BrowserWiring;

/// The console's main window: the live plots in the middle, docks around them (the walk and
/// its controls, the parameters, the link's health, the event log). It only wires the
/// session's signals to the widgets (SessionWiring) and the widgets' requests to the session.
/// The emergency stop's keys are the application's while the window lives
/// (widgets::EmergencyStopKeys); letting go of a commanded robot asks first (LetGoGuard).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(ConsoleSession& session, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// The one way to add a dock: `content` (its objectName names the dock, "<name>Dock", and
    /// keeps its place in the saved layout) in a scroll area, closable, movable and floatable,
    /// its toggle in View ▸ Panels. Returns the dock.
    QDockWidget* addDock(QWidget* content, const QString& title, Qt::DockWidgetArea area);
    /// The menus, for a panel's entries: File, Robot, View, Help.
    const WindowMenus& menus() const { return *menus_; }
    /// The asking before letting go of a commanded robot (also for a connection panel's
    /// Disconnect).
    LetGoGuard& letGo() const { return *letGo_; }
    /// "ZMP Console 0.1.0 — simulated robot": the application, its version, the target once.
    static QString titleFor(const QString& target);

public slots:
    void showAbout();
    void showUserGuide();

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void createDocks();
    void fitToScreen();
    void showRecordingState();

    ConsoleSession& session_;
    WindowMenus* menus_ = nullptr;
    LetGoGuard* letGo_ = nullptr;
    widgets::LivePlots* plots_ = nullptr;
    ConsolePanels panels_;
    RecentSessions* recent_ = nullptr;
    BrowserWiring* browser_ = nullptr;
    bool sizeDocksOnShow_ = false; ///< no saved layout: the docks are sized at the first show
};

} // namespace zmp::app
