#include "MainWindow.h"

#include "ConsoleSession.h"
#include "RecentSessions.h"

#include "core/Version.h"
#include "loop/LoopStateMachine.h"
#include "widgets/AboutDialog.h"
#include "widgets/EventLog.h"
#include "widgets/GaitSelector.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/LivePlots.h"
#include "widgets/ParameterPanel.h"
#include "widgets/WalkControls.h"
#include "widgets/WalkSummary.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QScrollArea>
#include <QStatusBar>
#include <QVBoxLayout>

namespace zmp::app {

MainWindow::MainWindow(ConsoleSession& session, QWidget* parent)
    : QMainWindow(parent)
    , session_(session) {
    setObjectName("mainWindow");
    setWindowTitle(QStringLiteral("%1 %2 — %3")
                       .arg(QString::fromUtf8(kApplicationName), QString::fromUtf8(kVersion),
                            session.target().describe()));
    resize(1400, 900);
    plots_ = new widgets::LivePlots(session.history(), session.robot().normalisation, this);
    setCentralWidget(plots_);
    createMenus();
    createDocks();
    linkState_ = new QLabel(tr("Not connected"), this);
    linkState_->setObjectName("linkStateLabel");
    statusBar()->addPermanentWidget(linkState_);
    connectSession();
    if (!session.recordingError().isEmpty()) {
        // Never silent: the operator sees that this run leaves no recording, and why.
        const QString text = tr("NOT RECORDING: %1").arg(session.recordingError());
        statusBar()->showMessage(text);
        events_->addText(QStringLiteral("recording"), text);
    } else {
        statusBar()->showMessage(session.recordingPath().isEmpty()
                                     ? tr("Not recording")
                                     : tr("Recording to %1").arg(session.recordingPath()));
    }
}

void MainWindow::createMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    // Replay (issue 14): a recording opens in a window of its own; this one stays live.
    recent_ = new RecentSessions(this, session_.robot());
    auto* openSession = file->addAction(tr("&Open session…"), recent_, &RecentSessions::openDialog);
    openSession->setObjectName("actionOpenSession");
    openSession->setShortcut(QKeySequence::Open);
    file->addMenu(recent_->menu());
    file->addSeparator();
    auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setObjectName("actionQuit");
    quit->setShortcut(QKeySequence::Quit);

    auto* help = menuBar()->addMenu(tr("&Help"));
    auto* about = help->addAction(tr("&About %1").arg(QString::fromUtf8(kApplicationName)), this,
                                  &MainWindow::showAbout);
    about->setObjectName("actionAbout");
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createDocks() {
    auto* side = new QWidget(this);
    auto* sideLayout = new QVBoxLayout(side);
    controls_ = new widgets::WalkControls(side);
    walk_ = new widgets::WalkSummary(side);
    gait_ = new widgets::GaitSelector(side);
    parameters_ = new widgets::ParameterPanel(session_.initialParameters(), side);
    auto* scroll = new QScrollArea(side);
    scroll->setWidget(parameters_);
    scroll->setWidgetResizable(true);
    sideLayout->addWidget(controls_);
    sideLayout->addWidget(walk_);
    sideLayout->addWidget(gait_);
    sideLayout->addWidget(scroll, 1);
    auto* sideDock = new QDockWidget(tr("Walk and parameters"), this);
    sideDock->setObjectName("walkDock");
    sideDock->setWidget(side);
    addDockWidget(Qt::RightDockWidgetArea, sideDock);

    link_ = new widgets::LinkStatusPanel(this);
    link_->setDescription(session_.target().describe());
    auto* linkDock = new QDockWidget(tr("Link"), this);
    linkDock->setObjectName("linkDock");
    linkDock->setWidget(link_);
    addDockWidget(Qt::BottomDockWidgetArea, linkDock);

    events_ = new widgets::EventLog(this);
    auto* eventDock = new QDockWidget(tr("Events"), this);
    eventDock->setObjectName("eventDock");
    eventDock->setWidget(events_);
    addDockWidget(Qt::BottomDockWidgetArea, eventDock);
}

void MainWindow::connectSession() {
    using widgets::WalkControls;
    connect(controls_, &WalkControls::connectRequested, &session_, &ConsoleSession::connectLink);
    connect(controls_, &WalkControls::disconnectRequested, &session_,
            &ConsoleSession::disconnectLink);
    connect(controls_, &WalkControls::standRequested, &session_, &ConsoleSession::stand);
    connect(controls_, &WalkControls::walkRequested, &session_, &ConsoleSession::walk);
    connect(controls_, &WalkControls::stopRequested, &session_, &ConsoleSession::stop);
    connect(controls_, &WalkControls::emergencyStopRequested, &session_,
            &ConsoleSession::emergencyStop);
    connect(controls_, &WalkControls::resumeRequested, &session_, &ConsoleSession::resume);
    connect(parameters_, &widgets::ParameterPanel::edited, &session_, &ConsoleSession::publish);

    loop::BalanceLoop* loop = session_.loop();
    connect(loop, &loop::BalanceLoop::stateChanged, this,
            [this](session::LoopState, session::LoopState to, const QString& reason) {
                controls_->setState(to, reason);
                gait_->setState(to);
                linkState_->setText(QString::fromLatin1(loop::toString(to)));
                if (to == session::LoopState::Holding) {
                    // Whose hold and why (the operator's, a fall, the robot's own watchdog).
                    statusBar()->showMessage(tr("Holding: %1").arg(reason));
                }
            });
    connect(loop, &loop::BalanceLoop::eventOccurred, events_, &widgets::EventLog::addEvent);
    connect(loop, &loop::BalanceLoop::refused, this, &MainWindow::showRefusal);
    connect(loop, &loop::BalanceLoop::statisticsUpdated, link_,
            &widgets::LinkStatusPanel::setStatistics);
    connect(loop, &loop::BalanceLoop::parametersApplied, parameters_,
            &widgets::ParameterPanel::setAppliedVersion);
    connect(loop, &loop::BalanceLoop::stepFinished, events_, &widgets::EventLog::addStepIndexes);
    connectWalk();
    connectGait();
}

void MainWindow::connectWalk() {
    // The walk is the session's loop::WalkRun (the button's and --walk's alike): its start, its
    // steps as they end, and its typed outcome with the result from WalkRun::finished.
    connect(&session_, &ConsoleSession::walkStarted, walk_, &widgets::WalkSummary::showStarted);
    connect(session_.loop(), &loop::BalanceLoop::stepFinished, walk_,
            &widgets::WalkSummary::showStepEnded);
    connect(&session_, &ConsoleSession::walkFinished, this, [this](const loop::WalkResult& r) {
        walk_->showResult(r);
        const QString line = walk_->text().replace(QLatin1Char('\n'), QStringLiteral(" — "));
        events_->addText(QStringLiteral("walk"), line);
        statusBar()->showMessage(line);
    });
    connect(&session_, &ConsoleSession::walkRefused, this,
            [this](const QString& why) { showRefusal(QStringLiteral("walk"), why); });
}

void MainWindow::connectGait() {
    gait_->setGaitInUse(session_.gaitDescription());
    connect(session_.loop(), &loop::BalanceLoop::gaitChanged, gait_,
            &widgets::GaitSelector::setGaitInUse);
    connect(gait_, &widgets::GaitSelector::designedRequested, &session_,
            [this] { session_.chooseGait({}); });
    connect(gait_, &widgets::GaitSelector::fileRequested, &session_, &ConsoleSession::chooseGait);
    connect(
        &session_, &ConsoleSession::gaitFileRefused, this,
        [this](const QString&, const QString& why) { showRefusal(QStringLiteral("gait"), why); });
}

void MainWindow::showRefusal(const QString& what, const QString& why) {
    events_->addText(QStringLiteral("refused"), what + QStringLiteral(": ") + why);
    statusBar()->showMessage(tr("Refused: %1: %2").arg(what, why));
}

void MainWindow::showAbout() {
    auto* dialog = new widgets::AboutDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open(); // window-modal, returns at once
}

} // namespace zmp::app
