#include "session/RecorderWorker.h"

#include "session/SessionError.h"

namespace zmp::session {

void RecorderCounters::setError(const std::string& message) {
    const std::lock_guard lock(errorMutex_);
    if (error_.empty()) {
        error_ = message; // the first failure is the one that explains the others
    }
}

std::string RecorderCounters::error() const {
    const std::lock_guard lock(errorMutex_);
    return error_;
}

RecorderWorker::RecorderWorker(std::unique_ptr<SessionWriter> writer, RecordQueue& queue,
                               RecorderCounters& counters, std::chrono::milliseconds flushInterval,
                               std::chrono::milliseconds checkpointInterval)
    : writer_(std::move(writer))
    , queue_(queue)
    , counters_(counters)
    , timer_(this)
    , checkpointInterval_(checkpointInterval)
    , lastCheckpoint_(std::chrono::steady_clock::now()) {
    timer_.setInterval(flushInterval);
    connect(&timer_, &QTimer::timeout, this, &RecorderWorker::drain);
}

RecorderWorker::~RecorderWorker() = default;

void RecorderWorker::start() {
    timer_.start();
}

void RecorderWorker::drain() {
    queue_.takeInto(batch_);
    if (batch_.empty() || !writer_) {
        return;
    }
    try {
        writer_->writeBlocks(batch_.sampleBlocks, batch_.events, batch_.parameterSets);
        counters_.samplesWritten.fetch_add(batch_.sampleCount, std::memory_order_relaxed);
        counters_.eventsWritten.fetch_add(batch_.events.size(), std::memory_order_relaxed);
        queue_.recycle(batch_); // its blocks are filled again at once, not at the next take
        counters_.transactions.fetch_add(1, std::memory_order_relaxed);
        counters_.fileBytes.store(writer_->fileBytes(), std::memory_order_relaxed);
        checkpointWhenDue();
    } catch (const SessionError& e) {
        if (e.kind() != SessionError::Kind::Busy) {
            fail(e.what());
            return;
        }
        // Another program holds the file's lock (a reader with a write transaction, a backup):
        // nothing was written, so the rows go back to wait for the next commit, never dropped.
        // The loop's thread is not held up: it only queues.
        counters_.busyWaits.fetch_add(1, std::memory_order_relaxed);
        queue_.putBack(batch_);
    }
}

void RecorderWorker::checkpointWhenDue() {
    const auto now = std::chrono::steady_clock::now();
    if (now - lastCheckpoint_ < checkpointInterval_) {
        return;
    }
    lastCheckpoint_ = now;
    // On this thread, between commits: the loop's thread never waits for it. Incomplete (a
    // reader holds old pages) is no failure: the next one catches up.
    if (writer_->checkpoint()) {
        counters_.checkpoints.fetch_add(1, std::memory_order_relaxed);
        counters_.rowsCheckpointed.store(counters_.samplesWritten.load() +
                                             counters_.eventsWritten.load(),
                                         std::memory_order_relaxed);
    }
}

void RecorderWorker::fail(const std::string& message) {
    // The batch in hand and whatever is still queued can no longer be written: refuse new rows,
    // count the lost ones, and say so once.
    queue_.close();
    std::uint64_t lost = batch_.size();
    batch_.clear();
    queue_.takeInto(batch_);
    lost += batch_.size();
    batch_.clear();
    counters_.unwritten.fetch_add(lost, std::memory_order_relaxed);
    counters_.failed.store(true, std::memory_order_relaxed);
    counters_.setError(message);
    timer_.stop();
    writer_.reset();
    emit failed(QString::fromStdString(message));
}

bool RecorderWorker::finish(const std::string& ended, const std::string& gait) {
    timer_.stop();
    queue_.close();
    // After close() nothing more can arrive: this takes the last rows. A file another program
    // still holds locked gets a few more busy timeouts, then what could not be written is
    // counted as unwritten and said, never dropped silently.
    constexpr int kCloseAttempts = 6;
    for (int attempt = 0; attempt < kCloseAttempts && writer_; ++attempt) {
        drain();
        if (queue_.pending() == 0) {
            break;
        }
    }
    if (writer_ && queue_.pending() > 0) {
        fail(std::to_string(queue_.pending()) +
             " rows not written: another program held the file locked at close");
    }
    if (writer_) {
        try {
            writer_->close(ended, gait);
            counters_.fileBytes.store(writer_->fileBytes(), std::memory_order_relaxed);
        } catch (const SessionError& e) {
            fail(e.what());
        }
        writer_.reset();
    }
    return !counters_.failed.load(std::memory_order_relaxed);
}

} // namespace zmp::session
