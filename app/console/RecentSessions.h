#pragma once

#include "robot/RobotDescription.h"

#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;
class QWidget;

namespace zmp::app {

/// File ▸ Open session… and File ▸ Recent sessions (issue 14): the sessions last replayed,
/// newest first, kept in the user's settings; opening one shows it in a ReplayWindow, and a file
/// that cannot be read says why in a message box (never silently).
class RecentSessions : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxRecent = 8;

    /// `window`: the parent of the replay windows and dialogs; `robot`: the description whose
    /// normalisation the replay's plots use (the live window's).
    RecentSessions(QWidget* window, robot::RobotDescription robot);

    /// The submenu, refilled each time it opens.
    QMenu* menu() const { return menu_; }
    QStringList recent() const;

public slots:
    /// Asks for a file (a file dialog) and replays it.
    void openDialog();
    /// Replays `path` in a new window; false (and a message box) when it is no session.
    bool open(const QString& path);

private:
    void remember(const QString& path);
    void refill();

    QWidget* window_;
    robot::RobotDescription robot_;
    QMenu* menu_;
};

} // namespace zmp::app
