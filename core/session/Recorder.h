#pragma once

#include "session/LoopSample.h"
#include "session/RecordQueue.h"
#include "session/RecorderStats.h"
#include "session/SessionEvent.h"
#include "session/SessionMetadata.h"
#include "session/SessionWriter.h"

#include <QObject>
#include <QThread>

#include <chrono>
#include <string>

namespace zmp::session {

class RecorderWorker;

/// Records one session into an SQLite file on a thread of its own. The balance loop's thread
/// calls record() (thread-safe, non-blocking, never dropping); the writer thread commits what
/// was queued every flush interval, in one transaction, and folds the log into the file every
/// checkpoint interval. What was committed survives a crash of the program. One Recorder records
/// one session: open(), record()..., close().
class Recorder : public QObject {
    Q_OBJECT
public:
    struct Options {
        /// How often the writer commits the queued rows: the most a crash can lose.
        std::chrono::milliseconds flushInterval{100};
        /// How often the writer folds the write-ahead log into the file (a PASSIVE checkpoint
        /// after a commit): what a crash that also loses the `-wal` can lose at most.
        std::chrono::milliseconds checkpointInterval{2000};
        SessionWriter::Options file;
    };

    explicit Recorder(QObject* parent = nullptr);
    ~Recorder() override; ///< closes the session if still open

    /// Creates the session file with its metadata (synchronously, so that a bad path is an error
    /// here: SessionError) and starts the writer thread.
    void open(const std::string& path, const SessionMetadata& metadata, const Options& options);
    void open(const std::string& path, const SessionMetadata& metadata);
    bool isOpen() const { return worker_ != nullptr; }

    /// Queues a row for the file; any thread, never blocks on I/O, never drops. False (and
    /// counted in stats().refused) only when no session is open or writing has failed.
    bool record(const LoopSample& sample);
    bool record(const SessionEvent& event);
    /// The parameter values in force from a period on, each time they change.
    bool record(const ParameterSetRecord& set);

    /// Writes everything queued, the summary (`ended`: how the recording ended, the walk's
    /// outcome, "unknown" when empty; `gait`: the gait walked last when it is not the
    /// metadata's), closes the file and stops the thread. Call it from the
    /// thread that opened, after the producers have stopped (later rows are refused). Returns
    /// false when writing failed at some point (errorString() says why). Idempotent.
    bool close(const std::string& ended = {}, const std::string& gait = {});

    RecorderStats stats() const;
    /// The first write failure's message; empty when none.
    std::string errorString() const { return counters_.error(); }

signals:
    /// Writing failed (disk full, I/O error); emitted from the writer thread, once.
    void failed(const QString& message);

private:
    bool counted(bool accepted);

    RecordQueue queue_;
    RecorderCounters counters_;
    QThread thread_;
    RecorderWorker* worker_ = nullptr;
    bool used_ = false;
};

} // namespace zmp::session
