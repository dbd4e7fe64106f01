#pragma once

#include <QObject>

namespace zmp::widgets {
class SessionBrowser;
}

namespace zmp::app {

class ConsoleSession;
class CsvExportRunner;
class MainWindow;
class RecentSessions;
class ReplayWindow;

/// The session browser in the console (issue 14), wired: its dock (beside the metrics), File ▸
/// Open session folder…, the Sessions menu's Session browser, Export session as CSV… and
/// Refresh; a row replays through RecentSessions and exports through a CsvExportRunner; the file
/// being recorded is the browser's recording. The replay window's own export (addReplayExport).
class BrowserWiring : public QObject {
    Q_OBJECT
public:
    BrowserWiring(MainWindow& window, const ConsoleSession& session, RecentSessions& recent);

    widgets::SessionBrowser* browser() const { return browser_; }
    CsvExportRunner* exporter() const { return exporter_; }

    /// The replay window's File menu: the samples of the time range its plots show, or of the
    /// whole session, as CSV (CsvExportRunner), and its plots as PNG or SVG (widgets::PlotExport).
    static CsvExportRunner* addReplayExport(ReplayWindow& replay);

private:
    widgets::SessionBrowser* browser_;
    CsvExportRunner* exporter_;
};

} // namespace zmp::app
