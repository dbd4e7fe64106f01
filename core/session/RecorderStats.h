#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

namespace zmp::session {

/// What a Recorder has done so far; a snapshot, safe to take from any thread.
struct RecorderStats {
    std::uint64_t samplesWritten = 0; ///< committed to the file
    std::uint64_t eventsWritten = 0;  ///< committed to the file
    std::uint64_t transactions = 0;   ///< commits so far
    std::uint64_t checkpoints = 0;    ///< complete checkpoints of the log into the file
    /// Rows (samples and events) in the file itself at the last complete checkpoint: what the
    /// file keeps without its -wal.
    std::uint64_t rowsCheckpointed = 0;
    std::uint64_t queueHighWater = 0; ///< the most rows ever waiting in the queue at once
    std::uint64_t pending = 0;        ///< rows waiting in the queue now
    std::uint64_t fileBytes = 0;      ///< the file's size after the last commit
    /// Rows accepted by record() that could not be written because writing failed; counted,
    /// never silent. 0 in a healthy session.
    std::uint64_t unwritten = 0;
    /// record() calls refused because no session was open (before open, after close or after a
    /// failure); the caller was told (record() returned false).
    std::uint64_t refused = 0;
    /// Commits that found the file locked by another program past the busy timeout; their rows
    /// stayed queued for the next commit.
    std::uint64_t busyWaits = 0;
    bool failed = false;

    std::uint64_t rowsWritten() const { return samplesWritten + eventsWritten; }
};

/// The counters a Recorder's writer thread updates and any thread reads.
struct RecorderCounters {
    std::atomic<std::uint64_t> samplesWritten{0};
    std::atomic<std::uint64_t> eventsWritten{0};
    std::atomic<std::uint64_t> transactions{0};
    std::atomic<std::uint64_t> checkpoints{0};
    std::atomic<std::uint64_t> rowsCheckpointed{0};
    std::atomic<std::uint64_t> fileBytes{0};
    std::atomic<std::uint64_t> unwritten{0};
    std::atomic<std::uint64_t> refused{0};
    std::atomic<std::uint64_t> busyWaits{0};
    std::atomic<bool> failed{false};

    void setError(const std::string& message);
    std::string error() const;

private:
    mutable std::mutex errorMutex_;
    std::string error_;
};

} // namespace zmp::session
