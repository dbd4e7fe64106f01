#pragma once

#include "loop/WhatIfRun.h"
#include "robot/RobotDescription.h"
#include "widgets/RerunDialog.h"
#include "widgets/RunComparison.h"

#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <optional>
#include <string>

class QAction;
class QMainWindow;
class QMenu;
class QThread;
class QTimer;
class QWidget;

namespace zmp::app {

/// "Re-run with other parameters…" (issue 14), in the Sessions menu (it asks for a session) and
/// in a replay window (the replayed one): the parameters in a widgets::RerunDialog, the re-run
/// (core's loop::WhatIfRun) on a worker thread with its progress and a cancel, then both walks
/// in a widgets::RunComparison window. Wiring only. One object per re-run dialog, deleted with
/// it (after its worker has stopped).
class RerunWiring : public QObject {
    Q_OBJECT
public:
    /// The Sessions menu's entry: asks for a session file, then opens its dialog.
    static QAction* addToSessionsMenu(QMenu* menu, QWidget* window,
                                      const robot::RobotDescription& robot);
    /// A replay window's Session menu with the entry for the file it replays.
    static QAction* addToReplay(QMainWindow& replay, const QString& path,
                                const robot::RobotDescription& robot);
    /// Opens the re-run dialog of `path` over `window`; nullptr (and a message box saying why)
    /// when the file cannot be re-run.
    static RerunWiring* open(QWidget* window, const QString& path,
                             const robot::RobotDescription& robot);

    ~RerunWiring() override;

    widgets::RerunDialog* dialog() const { return dialog_; }
    /// The window of the last finished re-run (null before one finished, or once closed).
    QWidget* comparisonWindow() const { return comparison_; }

signals:
    /// A re-run ended: shown (true), or refused, failed or cancelled (false; the dialog says why).
    void finished(bool shown);

private:
    RerunWiring(QWidget* window, QString path, robot::RobotDescription robot);
    void run();
    void onDone();
    void showProgress();

    QWidget* window_;
    QString path_;
    robot::RobotDescription robot_;
    QPointer<widgets::RerunDialog> dialog_;
    QPointer<QWidget> comparison_;
    QThread* worker_ = nullptr;
    QTimer* progress_ = nullptr;
    std::atomic<bool> cancel_{false};
    std::atomic<std::uint64_t> done_{0};
    // Written by the worker, read once it has finished.
    std::uint64_t total_ = 0;
    std::optional<loop::RerunResult> result_;
    widgets::RunComparison::Trace trace_;
    std::string error_;
    QString changed_;
};

} // namespace zmp::app
