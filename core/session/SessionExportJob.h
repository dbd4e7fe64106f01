#pragma once

#include "session/SessionReader.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <thread>

namespace zmp::session {

/// A session's samples exported as CSV in the background (issue 14, the console's export): the
/// very CSV `zmpctl session export` writes (exportSamplesCsv), on a worker thread of its own, with
/// its progress and a cancel that stops it after the row being written. The output is written
/// whole or not at all (control::ReplacingFile: a temporary file renamed at the end): a
/// cancelled or failed export leaves no file behind and an older file as it was. One export at
/// a time per job.
class SessionExportJob : public QObject {
    Q_OBJECT
public:
    struct Request {
        QString session; ///< the recording read
        QString output;  ///< the CSV written
        SampleRange range = SampleRange::all();
    };

    explicit SessionExportJob(QObject* parent = nullptr);
    /// Cancels an export under way and waits for its thread (no file is left half written).
    ~SessionExportJob() override;

    /// Starts `request` on a worker thread. False, with *why, when an export is under way or the
    /// output is refused (exportOutputProblem); the session itself is opened on the worker, and
    /// a session that cannot be read ends in failed().
    bool start(const Request& request, QString* why = nullptr);
    /// Asks the export under way to stop; it ends in cancelled() (or, had it just written its
    /// last row, finished()).
    void cancel();
    bool running() const { return running_; }

signals:
    /// How far it is, 0 .. 1000 (by the samples' time over the exported span); emitted when the
    /// value changes, from the worker thread (queued to receivers in other threads).
    void progressed(int permille);
    void finished(const QString& output, qulonglong rows);
    void failed(const QString& output, const QString& why);
    void cancelled(const QString& output);

private:
    void run(const Request& request);

    std::thread worker_;
    std::atomic<bool> running_{false};
    std::atomic<bool> cancel_{false};
};

} // namespace zmp::session
