#include "MainWindow.h"

#include "core/Version.h"
#include "widgets/AboutDialog.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>

namespace zmp::app {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent) {
    setObjectName("mainWindow");
    setWindowTitle(QStringLiteral("%1 %2").arg(QString::fromUtf8(kApplicationName),
                                               QString::fromUtf8(kVersion)));
    resize(1280, 800);
    createMenus();
    auto* linkState = new QLabel(tr("Not connected"), this);
    linkState->setObjectName("linkStateLabel");
    statusBar()->addPermanentWidget(linkState);
}

void MainWindow::createMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setObjectName("actionQuit");
    quit->setShortcut(QKeySequence::Quit);

    auto* help = menuBar()->addMenu(tr("&Help"));
    auto* about = help->addAction(tr("&About %1").arg(QString::fromUtf8(kApplicationName)), this,
                                  &MainWindow::showAbout);
    about->setObjectName("actionAbout");
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::showAbout() {
    auto* dialog = new widgets::AboutDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open(); // window-modal, returns at once
}

} // namespace zmp::app
