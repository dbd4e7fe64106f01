#pragma once

#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/SampleBlock.h"
#include "session/SessionEvent.h"

#include <atomic>
#include <cstddef>
#include <mutex>
#include <vector>

namespace zmp::session {

/// The queue from the balance loop to the recorder: any number of producers, one consumer; it
/// never drops and never waits for the disk. A push is a copy under a mutex that the consumer
/// only holds to swap lists. Samples are queued in blocks of a fixed capacity (SampleBlock),
/// never in one vector that grows: a queue that lengthens (a flood, a file locked for seconds)
/// never reallocates and copies what it holds on the loop's thread, and the blocks the consumer
/// has written come back to be filled again, so the steady state allocates nothing.
class RecordQueue {
public:
    static constexpr std::size_t kSamplesPerBlock = SampleBlock::kCapacity;
    /// Blocks kept for reuse beyond those in use: at 100 Hz the consumer writes one while the
    /// producer fills another, and they take turns. The rest are unmapped.
    static constexpr std::size_t kSpareBlocks = 2;

    /// What the consumer takes at once: the rows queued since its last take, in order.
    struct Batch {
        std::vector<SampleBlock> sampleBlocks; ///< the samples, block after block
        std::size_t sampleCount = 0;           ///< the samples in all blocks
        std::vector<SessionEvent> events;
        std::vector<ParameterSetRecord> parameterSets;

        std::size_t size() const { return sampleCount + events.size() + parameterSets.size(); }
        bool empty() const { return size() == 0; }
        void clear();
    };

    /// Queues a row; false only when the queue was closed (the row is not queued).
    bool push(const LoopSample& sample);
    bool push(const SessionEvent& event);
    bool push(const ParameterSetRecord& set);

    /// Swaps the queued rows into `batch`; what `batch` held is given back to the queue emptied
    /// (recycle()), so that its blocks and capacity are reused.
    void takeInto(Batch& batch);
    /// Gives a written batch's blocks and capacity back to the queue; `batch` is left empty.
    void recycle(Batch& batch);
    /// Puts a batch the consumer could not write back in front of what was queued since, so
    /// that the rows keep their order; `batch` is left empty.
    void putBack(Batch& batch);

    /// Maps and touches the spare blocks now (on the caller's thread, e.g. when a recording
    /// opens), so that neither the first push nor the first after a take maps or faults memory
    /// in on the producer's thread.
    void prepareBlocks();
    /// Blocks kept ready for the next samples.
    std::size_t spareBlocks() const;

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
    /// The block the next sample goes into (the mutex held).
    SampleBlock& blockWithRoom();
    void noteSize(); ///< the mutex held
    void recycleLocked(Batch& batch);

    mutable std::mutex mutex_;
    Batch queued_;
    std::vector<SampleBlock> spare_; ///< emptied blocks, their capacity kept
    bool closed_ = false;
    std::atomic<std::size_t> highWater_{0};
};

} // namespace zmp::session
