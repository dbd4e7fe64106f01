#include "MainWindow.h"

#include "AnalysisWiring.h"
#include "BrowserWiring.h"
#include "ConnectionDocks.h"
#include "ConsoleSession.h"
#include "ExperimentsWiring.h"
#include "LetGoGuard.h"
#include "RecentSessions.h"
#include "RerunWiring.h"
#include "SessionWiring.h"
#include "TrainingWiring.h"
#include "UserGuideLocation.h"
#include "WindowMenus.h"

#include "core/Version.h"
#include "widgets/AboutDialog.h"
#include "widgets/DockScroll.h"
#include "widgets/EmergencyStopKeys.h"
#include "widgets/EventLog.h"
#include "widgets/GaitSelector.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/LivePlots.h"
#include "widgets/MetricsTable.h"
#include "widgets/ParameterPanel.h"
#include "widgets/PlotExport.h"
#include "widgets/SessionBrowser.h"
#include "widgets/SettingsStore.h"
#include "widgets/UserGuideDialog.h"
#include "widgets/WalkControls.h"
#include "widgets/WalkSummary.h"
#include "widgets/WindowFit.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QScreen>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

#include <utility>

namespace zmp::app {

MainWindow::MainWindow(ConsoleSession& session, QWidget* parent)
    : QMainWindow(parent)
    , session_(session) {
    setObjectName("mainWindow");
    setWindowTitle(titleFor(session.target().kind == ConnectionTarget::Kind::Simulator
                                ? tr("simulated robot")
                                : session.target().describe()));
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea); // the walk column, full height
    // Esc and Space stop the robot from anywhere in the application while this window lives.
    auto* keys = new widgets::EmergencyStopKeys(this);
    connect(keys, &widgets::EmergencyStopKeys::triggered, &session_,
            &ConsoleSession::emergencyStop);
    plots_ = new widgets::LivePlots(session.history(), session.robot().normalisation, this);
    setCentralWidget(plots_);
    menus_ = new WindowMenus(*this);
    letGo_ = new LetGoGuard(session_, *this);
    createDocks();
    panels_.linkState = new QLabel(tr("Not connected"), this);
    panels_.linkState->setObjectName("linkStateLabel");
    statusBar()->addPermanentWidget(panels_.linkState);

    auto* file = menus_->file();
    // Replay (issue 14): a recording opens in a window of its own; this one stays live.
    recent_ = new RecentSessions(this, session_.robot());
    auto* openSession = file->addAction(tr("&Open session…"), recent_, &RecentSessions::openDialog);
    openSession->setObjectName("actionOpenSession");
    openSession->setShortcut(QKeySequence::Open);
    file->addMenu(recent_->menu());
    RerunWiring::addToSessionsMenu(menus_->sessions(), this, session_.robot()); // issue 14
    browser_ = new BrowserWiring(*this, session_, *recent_); // issue 14: the browser, export
    new ExperimentsWiring(*this, *menus_->experiments(), *browser_->browser()); // issue 15
    file->addSeparator();
    file->addAction(plots_->exporter()->action());
    connect(plots_->exporter(), &widgets::PlotExport::exported, this, [this](const QString& path) {
        statusBar()->showMessage(tr("Plots saved: %1").arg(path));
    });
    connect(plots_->exporter(), &widgets::PlotExport::failed, this,
            [this](const QString&, const QString& why) {
                panels_.events->addText(QStringLiteral("refused"), tr("export: %1").arg(why));
                statusBar()->showMessage(tr("Refused: export: %1").arg(why));
            });
    auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setObjectName("actionQuit");
    quit->setShortcut(QKeySequence::Quit);
    auto* robot = menus_->robot();
    robot->addAction(tr("&Connect"), &session_, &ConsoleSession::connectLink)
        ->setObjectName("actionConnect");
    robot->addAction(tr("&Disconnect"), letGo_, &LetGoGuard::requestDisconnect)
        ->setObjectName("actionDisconnect");
    robot->addSeparator();
    const auto commands = panels_.controls->commandActions();
    robot->addActions(commands.mid(0, commands.size() - 1));
    robot->addSeparator();
    robot->addAction(panels_.parameters->applyAction()); // Ctrl+Return, the pending set whole
    robot->addAction(panels_.parameters->revertAction());
    robot->addSeparator();
    robot->addAction(commands.last()); // the emergency stop, apart
    auto* help = menus_->help();
    auto* guide = help->addAction(tr("&User guide"), this, &MainWindow::showUserGuide);
    guide->setObjectName("actionUserGuide");
    guide->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&About %1").arg(QString::fromUtf8(kApplicationName)), this,
                    &MainWindow::showAbout)
        ->setObjectName("actionAbout");
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

    panels_.status = statusBar();
    SessionWiring::connect(session_, panels_, *letGo_);
    auto* analysis = new AnalysisWiring(*this, *menus_->sessions(), *panels_.parameters);
    analysis->setSelection([b = browser_->browser()] { return b->selectedPaths(); });
    new TrainingWiring(*this, *menus_->sessions(), *panels_.parameters->controllerPanel(),
                       [b = browser_->browser()] { return b->selectedPaths(); }); // issue 14
    showRecordingState();
    fitToScreen();
    // The operator's layout, when there is one; else the docks sized again once the window is
    // shown at its size (before, the layout has not taken it).
    sizeDocksOnShow_ = !widgets::SettingsStore::restoreWindow(*this);
    plots_->setChoices(widgets::SettingsStore::section(QStringLiteral("plots")));
    // The last parameters come back pending, never applied by themselves; a set this version
    // cannot read is left out (the defaults stay) and said.
    if (const QString last = widgets::SettingsStore::section(QStringLiteral("parameters"))
                                 .value(QStringLiteral("pending"))
                                 .toString();
        !last.isEmpty()) {
        if (QString why; !panels_.parameters->fromJson(last, &why)) {
            panels_.events->addText(QStringLiteral("settings"),
                                    tr("the last parameters were not restored: %1").arg(why));
        }
    }
}

MainWindow::~MainWindow() = default;

QString MainWindow::titleFor(const QString& target) {
    // The application's display name is not set (main): the platform would append it and
    // name the application twice.
    return QStringLiteral("%1 %2 — %3")
        .arg(QString::fromUtf8(kApplicationName), QString::fromUtf8(kVersion), target);
}

QDockWidget* MainWindow::addDock(QWidget* content, const QString& title, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(content->objectName() + QStringLiteral("Dock"));
    dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                      QDockWidget::DockWidgetFloatable);
    dock->setWidget(new widgets::DockScroll(content, dock));
    addDockWidget(area, dock);
    QAction* toggle = dock->toggleViewAction();
    toggle->setObjectName(QStringLiteral("actionShow_") + dock->objectName());
    menus_->panels()->addAction(toggle);
    return dock;
}

void MainWindow::createDocks() {
    auto* walkPanel = new QWidget(this);
    walkPanel->setObjectName("walkPanel");
    auto* walkLayout = new QVBoxLayout(walkPanel);
    panels_.controls = new widgets::WalkControls(walkPanel);
    panels_.walk = new widgets::WalkSummary(walkPanel);
    panels_.gait = new widgets::GaitSelector(walkPanel);
    walkLayout->addWidget(panels_.controls);
    walkLayout->addWidget(panels_.walk);
    walkLayout->addWidget(panels_.gait);
    walkLayout->addStretch(1);
    auto* walkDock = addDock(walkPanel, tr("Walk"), Qt::RightDockWidgetArea);

    panels_.parameters =
        new widgets::ParameterPanel(session_.initialParameters(), session_.robot(), this);
    panels_.parameters->setRunningModel(session_.svrFiles());
    auto* parameterDock = addDock(panels_.parameters, tr("Parameters"), Qt::RightDockWidgetArea);
    splitDockWidget(walkDock, parameterDock, Qt::Vertical);

    panels_.link = new widgets::LinkStatusPanel(this);
    panels_.link->setDescription(session_.target().describe());
    auto* linkDock = addDock(panels_.link, tr("Link"), Qt::BottomDockWidgetArea);

    panels_.events = new widgets::EventLog(this);
    auto* eventDock = addDock(panels_.events, tr("Events"), Qt::BottomDockWidgetArea);
    splitDockWidget(linkDock, eventDock, Qt::Horizontal);
    new ConnectionDocks(session_, *panels_.link, *this, *linkDock); // issue 13: connect, disturb
    panels_.metrics = new widgets::MetricsTable(this);
    panels_.metrics->setObjectName("metrics");
    tabifyDockWidget(eventDock, addDock(panels_.metrics, tr("Metrics"), Qt::BottomDockWidgetArea));
    eventDock->raise();
    // Their sizes: fitToScreen(), once every dock is made.
}

void MainWindow::fitToScreen() {
    // The walk's state and buttons whole above the parameters, both as wide as they need; the
    // bottom docks as tall as the plots allow (widgets::WindowFit).
    if (const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen()) {
        widgets::WindowFit::fitTo(*this, *s);
    }
}

void MainWindow::showRecordingState() {
    if (!session_.recordingError().isEmpty()) {
        // Never silent: the operator sees that this run leaves no recording, and why.
        const QString text = tr("NOT RECORDING: %1").arg(session_.recordingError());
        statusBar()->showMessage(text);
        panels_.events->addText(QStringLiteral("recording"), text);
    } else {
        statusBar()->showMessage(session_.recordingPath().isEmpty()
                                     ? tr("Not recording")
                                     : tr("Recording to %1").arg(session_.recordingPath()));
    }
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (std::exchange(sizeDocksOnShow_, false)) {
        // Once the show's own layout is done (the status bar's and menus' final heights).
        QTimer::singleShot(0, this, [this] { widgets::WindowFit::sizeDocks(*this); });
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!letGo_->allowClose()) {
        event->ignore(); // asked, or holding the robot first: closes again once the link is
        return;
    }
    widgets::SettingsStore::saveWindow(*this);
    widgets::SettingsStore::setSection(QStringLiteral("plots"), plots_->choices());
    widgets::SettingsStore::setSection(QStringLiteral("parameters"),
                                       {{QStringLiteral("pending"), panels_.parameters->toJson()}});
    event->accept();
}

void MainWindow::showAbout() {
    // Not modal: the emergency stop's button stays within reach while it is open.
    auto* dialog = new widgets::AboutDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

void MainWindow::showUserGuide() {
    const UserGuideLocation where = UserGuideLocation::find();
    auto* dialog = new widgets::UserGuideDialog(where.path, where.searched, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

} // namespace zmp::app
