#pragma once

#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/SessionEvent.h"

#include <atomic>
#include <cstddef>
#include <mutex>
#include <vector>

namespace zmp::session {

/// The queue from the balance loop to the recorder: any number of producers, one consumer; it
/// never drops and never waits for the disk. A push is a push_back under a mutex that the
/// consumer only holds to swap vectors, so the producer's critical section is a copy, and in the
/// steady state not even an allocation (the consumer hands its emptied vectors back).
class RecordQueue {
public:
    /// What the consumer takes at once: the rows queued since its last take, in order.
    struct Batch {
        std::vector<LoopSample> samples;
        std::vector<SessionEvent> events;
        std::vector<ParameterSetRecord> parameterSets;

        std::size_t size() const { return samples.size() + events.size() + parameterSets.size(); }
        bool empty() const { return size() == 0; }
        void clear();
    };

    /// Queues a row; false only when the queue was closed (the row is not queued).
    bool push(const LoopSample& sample);
    bool push(const SessionEvent& event);
    bool push(const ParameterSetRecord& set);

    /// Swaps the queued rows into `batch`, whose (emptied) vectors are given back to the queue
    /// so that their capacity is reused.
    void takeInto(Batch& batch);
    /// Puts a batch the consumer could not write back in front of what was queued since, so
    /// that the rows keep their order; `batch` is left empty.
    void putBack(Batch& batch);

    /// Refuses every later push; what was queued stays to be taken.
    void close();
    /// Accepts pushes again (a new queue accepts them).
    void open();
    bool isClosed() const;

    /// The most rows ever queued at once (the consumer's worst lag, in rows).
    std::size_t highWater() const { return highWater_.load(std::memory_order_relaxed); }
    /// The rows queued now.
    std::size_t pending() const;

private:
    template <class Row> bool pushInto(std::vector<Row>& rows, const Row& row);

    mutable std::mutex mutex_;
    Batch queued_;
    bool closed_ = false;
    std::atomic<std::size_t> highWater_{0};
};

} // namespace zmp::session
