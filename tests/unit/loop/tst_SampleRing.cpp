#include "loop/SampleRing.h"

#include <QtTest>

#include <thread>

class TestSampleRing : public QObject {
    Q_OBJECT
private slots:
    void capacityRoundsUpToAPowerOfTwo() {
        zmp::loop::SampleRing<int> ring(100);
        QCOMPARE(ring.capacity(), std::size_t{128});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, zmp::loop::SampleRing<int>(0));
    }

    void fullRingDropsAndCountsTheNewest() {
        zmp::loop::SampleRing<int> ring(4);
        for (int i = 0; i < 6; ++i) {
            ring.push(i);
        }
        QCOMPARE(ring.dropped(), std::uint64_t{2});
        QCOMPARE(ring.pushed(), std::uint64_t{4});
        std::vector<int> seen;
        ring.drain([&](int v) { seen.push_back(v); });
        QCOMPARE(seen, (std::vector<int>{0, 1, 2, 3})); // the oldest kept, in order
        QVERIFY(ring.push(9));
    }

    void producerAndConsumerThreadsLoseNothingButWhatIsCounted() {
        // Every value is either received, in order, or counted as dropped: pushed + dropped is the
        // number offered and the received sequence is strictly increasing.
        zmp::loop::SampleRing<std::uint64_t> ring(64);
        constexpr std::uint64_t kCount = 200000;
        std::vector<std::uint64_t> received;
        received.reserve(kCount);
        std::atomic<bool> done{false};
        std::thread consumer([&] {
            std::uint64_t v = 0;
            while (!done.load() || ring.size() > 0) {
                while (ring.pop(v)) {
                    received.push_back(v);
                }
                std::this_thread::yield();
            }
        });
        for (std::uint64_t i = 0; i < kCount; ++i) {
            ring.push(i);
        }
        done = true;
        consumer.join();
        QCOMPARE(ring.pushed() + ring.dropped(), kCount);
        QCOMPARE(static_cast<std::uint64_t>(received.size()), ring.pushed());
        for (std::size_t i = 1; i < received.size(); ++i) {
            QVERIFY(received[i] > received[i - 1]);
        }
    }
};

QTEST_APPLESS_MAIN(TestSampleRing)
#include "tst_SampleRing.moc"
