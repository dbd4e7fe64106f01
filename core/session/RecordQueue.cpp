#include "session/RecordQueue.h"

#include <utility>

namespace zmp::session {

void RecordQueue::Batch::clear() {
    samples.clear();
    events.clear();
    parameterSets.clear();
}

template <class Row> bool RecordQueue::pushInto(std::vector<Row>& rows, const Row& row) {
    const std::lock_guard lock(mutex_);
    if (closed_) {
        return false;
    }
    rows.push_back(row);
    const std::size_t size = queued_.size();
    if (size > highWater_.load(std::memory_order_relaxed)) {
        highWater_.store(size, std::memory_order_relaxed);
    }
    return true;
}

bool RecordQueue::push(const LoopSample& sample) {
    return pushInto(queued_.samples, sample);
}

bool RecordQueue::push(const SessionEvent& event) {
    return pushInto(queued_.events, event);
}

bool RecordQueue::push(const ParameterSetRecord& set) {
    return pushInto(queued_.parameterSets, set);
}

void RecordQueue::takeInto(Batch& batch) {
    batch.clear();
    const std::lock_guard lock(mutex_);
    std::swap(batch.samples, queued_.samples);
    std::swap(batch.events, queued_.events);
    std::swap(batch.parameterSets, queued_.parameterSets);
}

void RecordQueue::putBack(Batch& batch) {
    const std::lock_guard lock(mutex_);
    const auto prepend = [](auto& front, auto& queued) {
        front.insert(front.end(), queued.begin(), queued.end());
        std::swap(front, queued);
        front.clear();
    };
    prepend(batch.samples, queued_.samples);
    prepend(batch.events, queued_.events);
    prepend(batch.parameterSets, queued_.parameterSets);
}

void RecordQueue::close() {
    const std::lock_guard lock(mutex_);
    closed_ = true;
}

void RecordQueue::open() {
    const std::lock_guard lock(mutex_);
    closed_ = false;
}

bool RecordQueue::isClosed() const {
    const std::lock_guard lock(mutex_);
    return closed_;
}

std::size_t RecordQueue::pending() const {
    const std::lock_guard lock(mutex_);
    return queued_.size();
}

} // namespace zmp::session
