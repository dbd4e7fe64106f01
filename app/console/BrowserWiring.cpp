#include "BrowserWiring.h"

#include "ConsoleSession.h"
#include "CsvExportRunner.h"
#include "MainWindow.h"
#include "RecentSessions.h"
#include "ReplayWindow.h"
#include "WindowMenus.h"

#include "session/ReplayPlayer.h"
#include "session/SessionReader.h"
#include "widgets/LivePlots.h"
#include "widgets/PlotExport.h"
#include "widgets/SessionBrowser.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

#include <qwt_plot.h>
#include <qwt_scale_div.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace zmp::app {

namespace {

// The plots' axis bounds are sums in doubles (LivePlots: the first sample's time + the window
// - the window), so a bound can miss the sample drawn on it by a rounding: 0.01 + 20 - 20 is
// 0.010000000000001563, and the walk's first sample, at robot time 0.01 s, fell outside its own
// plot's range (finding 9b). A microsecond is far above such a rounding and far below a period.
constexpr double kAxisRounding_s = 1e-6;

// The samples the replay's plots show now, as a session-time range: the plots' time axis is the
// history's (robot time), so the range is that of the arrivals of the samples on it.
std::optional<session::SampleRange> shownRange(ReplayWindow& replay) {
    const widgets::SampleHistory& history = replay.history();
    const QwtScaleDiv& axis = replay.plots()->zmpPlot()->axisScaleDiv(QwtPlot::xBottom);
    const double from = axis.lowerBound() - kAxisRounding_s;
    const double to = axis.upperBound() + kAxisRounding_s;
    std::int64_t first = std::numeric_limits<std::int64_t>::max();
    std::int64_t last = std::numeric_limits<std::int64_t>::min();
    for (std::size_t i = 0; i < history.size(); ++i) {
        if (history.time(i) >= from && history.time(i) <= to) {
            first = std::min(first, history.at(i).arrival_ns);
            last = std::max(last, history.at(i).arrival_ns);
        }
    }
    if (first > last) {
        return std::nullopt;
    }
    const std::int64_t origin = replay.player().reader().timeOrigin_ns();
    return session::SampleRange::time(static_cast<double>(first - origin) / 1e9,
                                      static_cast<double>(last - origin) / 1e9);
}

} // namespace

BrowserWiring::BrowserWiring(MainWindow& window, const ConsoleSession& session,
                             RecentSessions& recent)
    : QObject(&window)
    , browser_(new widgets::SessionBrowser(&window))
    , exporter_(new CsvExportRunner(&window, window.statusBar())) {
    browser_->setRecordingPath(session.recordingPath());
    QDockWidget* dock = window.addDock(browser_, tr("Sessions"), Qt::BottomDockWidgetArea);
    if (auto* metrics = window.findChild<QDockWidget*>(QStringLiteral("metricsDock"))) {
        window.tabifyDockWidget(metrics, dock); // the bottom row keeps its height
    }
    // The event log stays the tab in front, as before the browser: the operator's first look.
    if (auto* events = window.findChild<QDockWidget*>(QStringLiteral("eventLogDock"))) {
        events->raise();
    }
    connect(browser_, &widgets::SessionBrowser::replayRequested, &recent, &RecentSessions::open);
    connect(browser_, &widgets::SessionBrowser::exportRequested, exporter_,
            [this](const QString& path) { exporter_->ask(path, session::SampleRange::all()); });
    connect(browser_, &widgets::SessionBrowser::message, window.statusBar(),
            [&window](const QString& text) { window.statusBar()->showMessage(text); });

    QMenu* file = window.menus().file();
    auto* folder = file->addAction(tr("Open session &folder…"), browser_,
                                   &widgets::SessionBrowser::chooseFolder);
    folder->setObjectName("actionOpenSessionFolder");
    QMenu* sessions = window.menus().sessions();
    auto* show = sessions->addAction(tr("Session &browser"), dock, [dock] {
        dock->show();
        dock->raise();
    });
    show->setObjectName("actionSessionBrowser");
    auto* exportCsv = sessions->addAction(tr("&Export session as CSV…"), browser_, [this] {
        if (const QString p = browser_->currentPath(); !p.isEmpty()) {
            exporter_->ask(p, session::SampleRange::all());
        } else {
            emit browser_->message(tr("Export: choose a session in the browser first"));
        }
    });
    exportCsv->setObjectName("actionExportSessionCsv");
    sessions->addAction(tr("&Refresh session list"), browser_, &widgets::SessionBrowser::refresh)
        ->setObjectName("actionRefreshSessions");
    sessions->addSeparator(); // the session tools' entries follow

    browser_->setFolders({ConsoleSession::dataFolder()});
}

CsvExportRunner* BrowserWiring::addReplayExport(ReplayWindow& replay) {
    auto* runner = new CsvExportRunner(&replay, replay.statusBar());
    QMenu* file = replay.menuBar()->addMenu(tr("&File"));
    file->setObjectName("replayFileMenu");
    file->addAction(tr("Export &shown range as CSV…"), runner,
                    [&replay, runner] {
                        if (const auto range = shownRange(replay)) {
                            runner->ask(replay.path(), *range,
                                        QStringLiteral("%1-%2s")
                                            .arg(range->from_s, 0, 'f', 1)
                                            .arg(range->to_s, 0, 'f', 1));
                        } else {
                            replay.statusBar()->showMessage(
                                tr("Export: the plots show no samples"));
                        }
                    })
        ->setObjectName("actionExportShownCsv");
    file->addAction(tr("Export &session as CSV…"), runner,
                    [&replay, runner] { runner->ask(replay.path(), session::SampleRange::all()); })
        ->setObjectName("actionExportSessionCsv");
    file->addAction(replay.plots()->exporter()->action());
    QObject::connect(replay.plots()->exporter(), &widgets::PlotExport::exported, &replay,
                     [&replay](const QString& path) {
                         replay.statusBar()->showMessage(tr("Plots saved: %1").arg(path));
                     });
    QObject::connect(replay.plots()->exporter(), &widgets::PlotExport::failed, &replay,
                     [&replay](const QString&, const QString& why) {
                         replay.statusBar()->showMessage(tr("Refused: export: %1").arg(why));
                     });
    return runner;
}

} // namespace zmp::app
