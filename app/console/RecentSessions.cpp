#include "RecentSessions.h"

#include "ReplayWindow.h"

#include "session/SessionError.h"
#include "widgets/FileChooser.h"
#include "widgets/Notice.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

namespace zmp::app {

namespace {
const QString kKey = QStringLiteral("replay/recent");
}

RecentSessions::RecentSessions(QWidget* window, robot::RobotDescription robot)
    : QObject(window)
    , window_(window)
    , robot_(std::move(robot))
    , menu_(new QMenu(tr("Recent sessions"), window)) {
    menu_->setObjectName("menuRecentSessions");
    connect(menu_, &QMenu::aboutToShow, this, &RecentSessions::refill);
    refill();
}

QStringList RecentSessions::recent() const {
    return QSettings().value(kKey).toStringList().mid(0, kMaxRecent);
}

void RecentSessions::remember(const QString& path) {
    QStringList list = recent();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    list.removeAll(absolute);
    list.prepend(absolute);
    QSettings().setValue(kKey, list.mid(0, kMaxRecent));
}

void RecentSessions::refill() {
    menu_->clear();
    const QStringList list = recent();
    for (const QString& path : list) {
        menu_->addAction(QFileInfo(path).fileName(), this, [this, path] { open(path); })
            ->setToolTip(path);
    }
    if (list.isEmpty()) {
        menu_->addAction(tr("(none yet)"))->setEnabled(false);
    }
}

void RecentSessions::openDialog() {
    widgets::chooseFile(window_,
                        {tr("Open session"), QString(), tr("Sessions (*.db);;All files (*)")},
                        [this](const QString& path) { open(path); });
}

bool RecentSessions::open(const QString& path) {
    try {
        auto* replay = new ReplayWindow(path, robot_, window_);
        replay->setWindowFlag(Qt::Window); // a window of its own, not a child widget
        replay->show();
        remember(path);
        return true;
    } catch (const session::SessionError& e) {
        widgets::showNotice(window_, QMessageBox::Warning, tr("Open session"),
                            tr("Cannot replay this file:\n%1").arg(QString::fromUtf8(e.what())),
                            QStringLiteral("replayRefused"));
        return false;
    }
}

} // namespace zmp::app
