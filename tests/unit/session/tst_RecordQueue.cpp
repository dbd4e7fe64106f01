// The recorder's queue on its own: samples come out in the order pushed across its blocks; a
// long queue never moves what it already holds (no reallocate-and-copy on the loop's thread);
// a batch put back goes in front of what was queued since; written blocks are filled again
// rather than allocated anew; a closed queue refuses.
#include "session/RecordQueue.h"

#include <QtTest>

#include <set>

using namespace zmp::session;

namespace {

constexpr std::size_t kBlock = RecordQueue::kSamplesPerBlock;

LoopSample numbered(std::uint64_t period) {
    LoopSample s;
    s.period = period;
    return s;
}

void pushRange(RecordQueue& queue, std::uint64_t from, std::uint64_t to) {
    for (std::uint64_t p = from; p < to; ++p) {
        QVERIFY(queue.push(numbered(p)));
    }
}

// The periods of a batch's samples, block after block.
std::vector<std::uint64_t> periods(const RecordQueue::Batch& batch) {
    std::vector<std::uint64_t> out;
    for (const auto& block : batch.sampleBlocks) {
        for (const LoopSample& s : block) {
            out.push_back(s.period);
        }
    }
    return out;
}

std::vector<std::uint64_t> iota(std::uint64_t from, std::uint64_t to) {
    std::vector<std::uint64_t> out;
    for (std::uint64_t p = from; p < to; ++p) {
        out.push_back(p);
    }
    return out;
}

} // namespace

class TestRecordQueue : public QObject {
    Q_OBJECT
private slots:
    void samplesComeOutInOrderAcrossBlocks() {
        RecordQueue queue;
        const std::uint64_t n = 3 * kBlock + 5;
        pushRange(queue, 0, n);
        QVERIFY(queue.push(SessionEvent{}));
        QCOMPARE(queue.pending(), n + 1);
        QCOMPARE(queue.highWater(), n + 1);
        RecordQueue::Batch batch;
        queue.takeInto(batch);
        QCOMPARE(queue.pending(), std::size_t{0});
        QCOMPARE(batch.sampleCount, n);
        QCOMPARE(batch.size(), n + 1);
        QCOMPARE(batch.sampleBlocks.size(), std::size_t{4});
        for (const auto& block : batch.sampleBlocks) {
            QVERIFY(block.size() <= kBlock);
        }
        QCOMPARE(periods(batch), iota(0, n));
    }

    // The vector that grew in place of blocks copied everything it held on each doubling, on
    // the loop's thread and under the queue's lock.
    void aLongQueueNeverMovesWhatItHolds() {
        RecordQueue queue;
        QVERIFY(queue.push(numbered(0)));
        RecordQueue::Batch batch;
        queue.takeInto(batch); // to see where the first sample lies
        const LoopSample* first = batch.sampleBlocks.front().data();
        queue.putBack(batch);
        pushRange(queue, 1, 20 * kBlock);
        queue.takeInto(batch);
        QCOMPARE(batch.sampleBlocks.front().data(), first);
        QCOMPARE(batch.sampleBlocks.size(), std::size_t{20});
        for (const auto& block : batch.sampleBlocks) {
            QCOMPARE(block.size(), kBlock);
        }
        QCOMPARE(periods(batch), iota(0, 20 * kBlock));
    }

    void aBatchPutBackGoesBeforeWhatCameSince() {
        RecordQueue queue;
        const std::uint64_t first = kBlock + kBlock / 2; // the last block taken has room
        pushRange(queue, 0, first);
        queue.push(SessionEvent{1, 0, SessionEvent::Kind{}, "a"});
        RecordQueue::Batch batch;
        queue.takeInto(batch);
        const std::uint64_t second = first + kBlock + 7;
        pushRange(queue, first, second);
        queue.push(SessionEvent{2, 0, SessionEvent::Kind{}, "b"});
        queue.putBack(batch); // the commit failed: these go first
        QCOMPARE(batch.size(), std::size_t{0});
        QCOMPARE(batch.sampleBlocks.size(), std::size_t{0});
        QCOMPARE(queue.pending(), second + 2);
        pushRange(queue, second, second + 3); // after the put-back, at the end
        queue.takeInto(batch);
        QCOMPARE(batch.sampleCount, second + 3);
        QCOMPARE(periods(batch), iota(0, second + 3));
        QCOMPARE(batch.events.size(), std::size_t{2});
        QCOMPARE(batch.events[0].time_ns, std::int64_t{1});
        QCOMPARE(batch.events[1].time_ns, std::int64_t{2});
    }

    // With nothing queued since, the batch's own last block takes the next samples.
    void aBatchPutBackIntoAnEmptyQueueIsContinued() {
        RecordQueue queue;
        pushRange(queue, 0, 10);
        RecordQueue::Batch batch;
        queue.takeInto(batch);
        queue.putBack(batch);
        pushRange(queue, 10, 20);
        queue.takeInto(batch);
        QCOMPARE(batch.sampleBlocks.size(), std::size_t{1});
        QCOMPARE(periods(batch), iota(0, 20));
    }

    // As many as the queue keeps spare; the others are given back to the system.
    void writtenBlocksAreFilledAgain() {
        constexpr std::size_t kSpare = RecordQueue::kSpareBlocks;
        RecordQueue queue;
        pushRange(queue, 0, kSpare * kBlock);
        RecordQueue::Batch batch;
        queue.takeInto(batch);
        std::set<const LoopSample*> written;
        for (const auto& block : batch.sampleBlocks) {
            written.insert(block.data());
        }
        queue.recycle(batch);
        QCOMPARE(batch.size(), std::size_t{0});
        pushRange(queue, 0, kSpare * kBlock);
        queue.takeInto(batch);
        for (const auto& block : batch.sampleBlocks) {
            QVERIFY(written.count(block.data()) == 1);
        }
        // takeInto gives back what the batch held, as recycle() does: the next push fills one.
        written.clear();
        for (const auto& block : batch.sampleBlocks) {
            written.insert(block.data());
        }
        queue.takeInto(batch); // nothing queued: only gives its blocks back
        QCOMPARE(batch.size(), std::size_t{0});
        pushRange(queue, 0, kBlock);
        queue.takeInto(batch);
        QCOMPARE(batch.sampleCount, kBlock);
        QVERIFY(written.count(batch.sampleBlocks.front().data()) == 1);
    }

    // Prepared blocks are the ones the first samples go into, and the ones after a take.
    void preparedBlocksTakeTheFirstSamples() {
        RecordQueue queue;
        QCOMPARE(queue.spareBlocks(), std::size_t{0});
        queue.prepareBlocks();
        QCOMPARE(queue.spareBlocks(), RecordQueue::kSpareBlocks);
        QVERIFY(queue.push(numbered(0)));
        QCOMPARE(queue.spareBlocks(), RecordQueue::kSpareBlocks - 1);
        RecordQueue::Batch batch;
        queue.takeInto(batch);
        QVERIFY(queue.push(numbered(1)));
        QCOMPARE(queue.spareBlocks(), RecordQueue::kSpareBlocks - 2);
        queue.prepareBlocks(); // tops up to the spare count, never beyond
        QCOMPARE(queue.spareBlocks(), RecordQueue::kSpareBlocks);
        queue.recycle(batch);
        QCOMPARE(queue.spareBlocks(), RecordQueue::kSpareBlocks);
    }

    void aClosedQueueRefusesButKeepsWhatItHolds() {
        RecordQueue queue;
        pushRange(queue, 0, 5);
        queue.close();
        QVERIFY(queue.isClosed());
        QVERIFY(!queue.push(numbered(5)));
        QVERIFY(!queue.push(SessionEvent{}));
        QVERIFY(!queue.push(ParameterSetRecord{}));
        QCOMPARE(queue.pending(), std::size_t{5});
        RecordQueue::Batch batch;
        queue.takeInto(batch);
        QCOMPARE(periods(batch), iota(0, 5));
        queue.open();
        QVERIFY(queue.push(numbered(6)));
    }
};

QTEST_APPLESS_MAIN(TestRecordQueue)
#include "tst_RecordQueue.moc"
