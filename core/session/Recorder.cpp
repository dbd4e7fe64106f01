#include "session/Recorder.h"

#include "session/RecorderWorker.h"

#include <stdexcept>

namespace zmp::session {

Recorder::Recorder(QObject* parent)
    : QObject(parent) {
    queue_.close(); // nothing is accepted before open()
    thread_.setObjectName(QStringLiteral("zmp-recorder"));
}

Recorder::~Recorder() {
    close();
}

void Recorder::open(const std::string& path, const SessionMetadata& metadata) {
    open(path, metadata, Options{});
}

void Recorder::open(const std::string& path, const SessionMetadata& metadata,
                    const Options& options) {
    if (used_) {
        throw std::logic_error("Recorder::open: a Recorder records one session");
    }
    auto writer = std::make_unique<SessionWriter>(path, metadata, options.file);
    queue_.prepareBlocks(); // here, not on the loop's thread at its first record()
    used_ = true;
    worker_ = new RecorderWorker(std::move(writer), queue_, counters_, options.flushInterval,
                                 options.checkpointInterval);
    worker_->moveToThread(&thread_);
    connect(worker_, &RecorderWorker::failed, this, &Recorder::failed, Qt::DirectConnection);
    queue_.open();
    thread_.start();
    QMetaObject::invokeMethod(worker_, &RecorderWorker::start, Qt::QueuedConnection);
}

bool Recorder::record(const LoopSample& sample) {
    return counted(queue_.push(sample));
}

bool Recorder::record(const SessionEvent& event) {
    return counted(queue_.push(event));
}

bool Recorder::record(const ParameterSetRecord& set) {
    return counted(queue_.push(set));
}

bool Recorder::counted(bool accepted) {
    if (!accepted) {
        counters_.refused.fetch_add(1, std::memory_order_relaxed);
    }
    return accepted;
}

bool Recorder::close(const std::string& ended, const std::string& gait) {
    if (!worker_) {
        return !counters_.failed.load();
    }
    bool ok = false;
    RecorderWorker* worker = worker_;
    QMetaObject::invokeMethod(
        worker_, [worker, &ok, &ended, &gait] { ok = worker->finish(ended, gait); },
        Qt::BlockingQueuedConnection);
    thread_.quit();
    thread_.wait();
    delete worker_; // its thread has finished: safe to delete from here
    worker_ = nullptr;
    return ok;
}

RecorderStats Recorder::stats() const {
    RecorderStats s;
    s.samplesWritten = counters_.samplesWritten.load(std::memory_order_relaxed);
    s.eventsWritten = counters_.eventsWritten.load(std::memory_order_relaxed);
    s.transactions = counters_.transactions.load(std::memory_order_relaxed);
    s.checkpoints = counters_.checkpoints.load(std::memory_order_relaxed);
    s.rowsCheckpointed = counters_.rowsCheckpointed.load(std::memory_order_relaxed);
    s.fileBytes = counters_.fileBytes.load(std::memory_order_relaxed);
    s.unwritten = counters_.unwritten.load(std::memory_order_relaxed);
    s.refused = counters_.refused.load(std::memory_order_relaxed);
    s.busyWaits = counters_.busyWaits.load(std::memory_order_relaxed);
    s.failed = counters_.failed.load(std::memory_order_relaxed);
    s.queueHighWater = queue_.highWater();
    s.pending = queue_.pending();
    return s;
}

} // namespace zmp::session
