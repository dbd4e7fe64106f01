#pragma once

#include "session/RecordQueue.h"
#include "session/RecorderStats.h"
#include "session/SessionWriter.h"

#include <QObject>
#include <QTimer>

#include <chrono>
#include <memory>

namespace zmp::session {

/// The Recorder's writer: lives on the recorder thread, owns the session file, and drains the
/// queue into it in one transaction every flush interval, and checkpoints the log into the file
/// every checkpoint interval. Internal to Recorder.
class RecorderWorker : public QObject {
    Q_OBJECT
public:
    RecorderWorker(std::unique_ptr<SessionWriter> writer, RecordQueue& queue,
                   RecorderCounters& counters, std::chrono::milliseconds flushInterval,
                   std::chrono::milliseconds checkpointInterval);
    ~RecorderWorker() override;

    /// On the worker's thread: starts the periodic drain.
    void start();
    /// On the worker's thread: stops the drain, writes everything still queued, closes the
    /// file. Returns false when writing failed at some point of the session.
    bool finish(const std::string& ended, const std::string& gait);

signals:
    /// Writing failed; the session ends there (the queue refuses further rows).
    void failed(const QString& message);

private:
    void drain();
    void checkpointWhenDue();
    void fail(const std::string& message);

    std::unique_ptr<SessionWriter> writer_;
    RecordQueue& queue_;
    RecorderCounters& counters_;
    RecordQueue::Batch batch_;
    QTimer timer_;
    std::chrono::milliseconds checkpointInterval_;
    std::chrono::steady_clock::time_point lastCheckpoint_;
};

} // namespace zmp::session
