#pragma once

#include <QObject>

class QAction;
class QMainWindow;
class QMenu;

namespace zmp::app {

/// The window's menu bar: File, Robot (the commands with their keys), Sessions (what is done
/// with recordings: re-run, estimate, the H law, training), Experiments (the paper's, on the
/// twin), View (every dock's toggle under Panels,
/// the colour scheme), Help. Panels add their own entries to these.
class WindowMenus : public QObject {
    Q_OBJECT
public:
    explicit WindowMenus(QMainWindow& window);

    QMenu* file() const { return file_; }
    QMenu* robot() const { return robot_; }
    QMenu* sessions() const { return sessions_; }
    QMenu* experiments() const { return experiments_; }
    QMenu* view() const { return view_; }
    /// View ▸ Panels: one toggle per dock (MainWindow::addDock puts them there).
    QMenu* panels() const { return panels_; }
    QMenu* help() const { return help_; }

private:
    void addAppearance();

    QMenu* file_ = nullptr;
    QMenu* robot_ = nullptr;
    QMenu* sessions_ = nullptr;
    QMenu* experiments_ = nullptr;
    QMenu* view_ = nullptr;
    QMenu* panels_ = nullptr;
    QMenu* help_ = nullptr;
};

} // namespace zmp::app
