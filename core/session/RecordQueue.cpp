#include "session/RecordQueue.h"

#include <iterator>
#include <utility>

namespace zmp::session {

void RecordQueue::Batch::clear() {
    sampleBlocks.clear();
    sampleCount = 0;
    events.clear();
    parameterSets.clear();
}

void RecordQueue::noteSize() {
    const std::size_t size = queued_.size();
    if (size > highWater_.load(std::memory_order_relaxed)) {
        highWater_.store(size, std::memory_order_relaxed);
    }
}

template <class Row> bool RecordQueue::pushInto(std::vector<Row>& rows, const Row& row) {
    const std::lock_guard lock(mutex_);
    if (closed_) {
        return false;
    }
    rows.push_back(row);
    noteSize();
    return true;
}

SampleBlock& RecordQueue::blockWithRoom() {
    std::vector<SampleBlock>& blocks = queued_.sampleBlocks;
    if (blocks.empty() || blocks.back().full()) {
        if (spare_.empty()) {
            blocks.emplace_back();
        } else {
            blocks.push_back(std::move(spare_.back()));
            spare_.pop_back();
        }
    }
    return blocks.back();
}

bool RecordQueue::push(const LoopSample& sample) {
    const std::lock_guard lock(mutex_);
    if (closed_) {
        return false;
    }
    // Never beyond the block's capacity: the copy is the only work, whatever the queue's length.
    blockWithRoom().push(sample);
    ++queued_.sampleCount;
    noteSize();
    return true;
}

bool RecordQueue::push(const SessionEvent& event) {
    return pushInto(queued_.events, event);
}

bool RecordQueue::push(const ParameterSetRecord& set) {
    return pushInto(queued_.parameterSets, set);
}

void RecordQueue::recycleLocked(Batch& batch) {
    for (SampleBlock& block : batch.sampleBlocks) {
        if (spare_.size() == kSpareBlocks) {
            break;
        }
        block.clear();
        spare_.push_back(std::move(block));
    }
    batch.clear(); // the outer vectors keep their capacity
}

void RecordQueue::recycle(Batch& batch) {
    const std::lock_guard lock(mutex_);
    recycleLocked(batch);
}

void RecordQueue::takeInto(Batch& batch) {
    const std::lock_guard lock(mutex_);
    recycleLocked(batch);
    std::swap(batch, queued_);
}

void RecordQueue::putBack(Batch& batch) {
    const std::lock_guard lock(mutex_);
    const auto prepend = [](auto& front, auto& queued) {
        front.insert(front.end(), std::make_move_iterator(queued.begin()),
                     std::make_move_iterator(queued.end()));
        std::swap(front, queued);
        front.clear();
    };
    // The batch's last block may have room: later samples go into the queue's own last block,
    // which follows it, so the order holds.
    prepend(batch.sampleBlocks, queued_.sampleBlocks);
    queued_.sampleCount += std::exchange(batch.sampleCount, 0);
    prepend(batch.events, queued_.events);
    prepend(batch.parameterSets, queued_.parameterSets);
}

void RecordQueue::prepareBlocks() {
    std::vector<SampleBlock> ready;
    for (std::size_t i = 0; i < kSpareBlocks; ++i) { // outside the lock: it takes a while
        ready.emplace_back().prefault();
    }
    const std::lock_guard lock(mutex_);
    for (SampleBlock& block : ready) {
        if (spare_.size() == kSpareBlocks) {
            break;
        }
        spare_.push_back(std::move(block));
    }
}

std::size_t RecordQueue::spareBlocks() const {
    const std::lock_guard lock(mutex_);
    return spare_.size();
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
