#include "ReplayWindow.h"
#include "BrowserWiring.h"
#include "RerunWiring.h"

#include "core/Version.h"
#include "robot/RobotDescription.h"
#include "session/ReplayPlayer.h"
#include "session/SessionReader.h"
#include "widgets/EventLog.h"
#include "widgets/LivePlots.h"
#include "widgets/ReplayBar.h"

#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>

namespace zmp::app {

namespace {
// What the plots show after a jump: as much as they show live (SampleHistory's window).
constexpr std::size_t kHistoryLimit = 20000;
} // namespace

ReplayWindow::ReplayWindow(const QString& path, const robot::RobotDescription& robot,
                           QWidget* parent)
    : QMainWindow(parent)
    , path_(path)
    , player_(std::make_unique<session::ReplayPlayer>(
          std::make_unique<session::SessionReader>(QFile::encodeName(path).toStdString()))) {
    setObjectName("replayWindow");
    setAttribute(Qt::WA_DeleteOnClose, parent != nullptr); // opened from the live window
    setWindowTitle(tr("REPLAY — %1 — %2")
                       .arg(QFileInfo(path).fileName(), QString::fromUtf8(kApplicationName)));
    // Within the screen (1366 x 768 too): the replay bar at the bottom must be reachable.
    const QRect screen = QGuiApplication::primaryScreen()
                             ? QGuiApplication::primaryScreen()->availableGeometry()
                             : QRect(0, 0, 1300, 820);
    resize(std::min(1300, screen.width()), std::min(820, screen.height() - 40));

    // The mode, where it cannot be missed: no robot is connected to this window.
    auto* banner =
        new QLabel(tr("REPLAY of %1 — a recording, not the robot: nothing here commands a robot")
                       .arg(QFileInfo(path).fileName()),
                   this);
    banner->setObjectName("replayBanner");
    banner->setAlignment(Qt::AlignCenter);
    banner->setStyleSheet(QStringLiteral("background: #2a4d8f; color: white; font-weight: bold; "
                                         "padding: 4px;"));
    plots_ = new widgets::LivePlots(history_, robot.normalisation, this);
    bar_ = new widgets::ReplayBar(*player_, this);
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(banner);
    layout->addWidget(bar_); // above the plots: in reach whatever the screen's height
    layout->addWidget(plots_, 1);
    setCentralWidget(central);

    events_ = new widgets::EventLog(this);
    auto* eventDock = new QDockWidget(tr("Events (recorded)"), this);
    eventDock->setObjectName("replayEventDock");
    eventDock->setWidget(events_);
    addDockWidget(Qt::RightDockWidgetArea, eventDock); // the plots keep the height

    const auto& reader = player_->reader();
    for (const std::string& warning : reader.warnings()) {
        notes_ << QString::fromStdString(warning);
    }
    if (!reader.limitations().empty()) {
        notes_ << QString::fromStdString(reader.limitations());
    }
    // Which clock the replay runs on: the robot's, or arrival time for a recording without it.
    const auto& clock = player_->cursor().clock();
    notes_ << QString::fromStdString(clock.explanation());
    statusBar()->showMessage(
        tr("Replay: %1 s recorded, on %2")
            .arg(player_->timeline().end_s - player_->timeline().start_s, 0, 'f', 2)
            .arg(clock.kind() == session::ReplayClock::Kind::Robot ? tr("the robot's clock")
                                                                   : tr("arrival time")));

    // Events at their recorded time on the replay's clock, not at the time they are shown.
    events_->showRecordedTimes(
        [this](std::int64_t ns) { return player_->cursor().clock().timeOfArrival(ns); });
    connect(player_.get(), &session::ReplayPlayer::samplesPlayed, this, &ReplayWindow::played);
    connect(player_.get(), &session::ReplayPlayer::eventsPlayed, this,
            [this](const std::vector<session::SessionEvent>& events) {
                for (const auto& e : events) {
                    events_->addEvent(e);
                }
            });
    connect(player_.get(), &session::ReplayPlayer::repositioned, this, &ReplayWindow::rebuild);
    connect(player_.get(), &session::ReplayPlayer::finished, this,
            [this] { statusBar()->showMessage(tr("Replay: the end of the recording")); });
    rebuild(player_->position_s());
    RerunWiring::addToReplay(*this, path, robot); // issue 14: what-if re-run of this session
    BrowserWiring::addReplayExport(*this); // issue 14: CSV of the shown range or all, the plots
    // Closes this window only (a live window stays): reachable without a window manager.
    QMenu* file = findChild<QMenu*>(QStringLiteral("replayFileMenu"));
    if (!file) {
        file = menuBar()->addMenu(tr("&File"));
    }
    file->addSeparator();
    auto* close = file->addAction(tr("&Close replay"), this, &QWidget::close);
    close->setObjectName("actionCloseReplay");
    close->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_W));
}

ReplayWindow::~ReplayWindow() = default;

void ReplayWindow::played(const std::vector<session::LoopSample>& samples) {
    for (const session::LoopSample& s : samples) {
        history_.append(s);
        if (partialStep_ && s.step == *partialStep_) {
            continue;
        }
        partialStep_.reset();
        if (const auto finished = metrics_->add(s)) {
            events_->addStepIndexes(finished->step, finished->xnRms, finished->nmRms_deg,
                                    finished->samples);
        }
    }
}

void ReplayWindow::rebuild(double t_s) {
    // A jump: what shows is what the live view would show at t: the plots' window up to t,
    // every event up to t; the step in progress is not measured (its start is behind).
    history_.clear();
    for (const session::LoopSample& s : player_->history(plots_->timeWindow(), kHistoryLimit)) {
        history_.append(s);
    }
    events_->clear();
    for (const QString& note : notes_) {
        events_->addText(QStringLiteral("replay"), note);
    }
    for (const session::SessionEvent& e : player_->eventsUpTo(t_s)) {
        events_->addEvent(e);
    }
    metrics_.emplace(
        session::recordedSensorX(player_->reader().metadata()).value_or(session::kPaperSensorX_m));
    const session::LoopSample* now = player_->cursor().current();
    partialStep_ = now ? std::optional<int>(now->step) : std::nullopt;
}

} // namespace zmp::app
