#pragma once

#include "session/SessionExportJob.h"

#include <QObject>
#include <QString>

class QProgressDialog;
class QStatusBar;
class QWidget;

namespace zmp::app {

/// The console's CSV export of a session (issue 14), wired: asks for the file (a dialog that does
/// not block the window), runs a session::SessionExportJob (a worker thread: the window goes on
/// processing events), shows its progress in a dialog whose Cancel stops it (no file is left),
/// and says how it ended in the status bar, or in a message box when it failed.
class CsvExportRunner : public QObject {
    Q_OBJECT
public:
    /// `window`: the parent of the dialogs; `status`: where the outcome is said.
    CsvExportRunner(QWidget* window, QStatusBar* status);

    /// Asks where to write `session`'s samples of `range` (`label`, e.g. "12.0-22.0 s", names
    /// the file proposed), then exports there.
    void ask(const QString& session, const session::SampleRange& range, const QString& label = {});
    /// Exports at once; false (and a message box) when refused.
    bool start(const QString& session, const QString& output, const session::SampleRange& range);

    session::SessionExportJob& job() { return job_; }
    QProgressDialog* progress() const { return progress_; }

signals:
    /// How the last export ended, as the status bar says it.
    void ended(const QString& text);

private:
    void end(const QString& text);
    void warn(const QString& text);

    QWidget* window_;
    QStatusBar* status_;
    session::SessionExportJob job_;
    QProgressDialog* progress_;
};

} // namespace zmp::app
