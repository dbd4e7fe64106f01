// The loop's latency window and the one percentile (loop/Percentile.h) it shares with the walk's
// summary: checked against a sorted array read at its nearest rank, and for what the window
// forgets (older than 10 s) and keeps (at most kMaxSamples).
#include "loop/LatencyWindow.h"
#include "loop/Percentile.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace zmp::loop;

namespace {

/// The oracle: sort, then the value at rank ceil(p n) (1-based; rank 0 counts as 1).
double sortedRank(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const auto n = static_cast<double>(v.size());
    const auto rank = std::max<long>(1, static_cast<long>(std::ceil(p * n)));
    return v[static_cast<std::size_t>(rank - 1)];
}

constexpr std::int64_t kSecondNs = 1'000'000'000;

} // namespace

class TestLatencyWindow : public QObject {
    Q_OBJECT
private slots:
    void percentileMatchesTheSortedArray() {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> latency(50e-6, 3e-3);
        for (std::size_t n : {1u, 2u, 3u, 10u, 99u, 100u, 101u, 1000u, 4097u}) {
            std::vector<double> v(n);
            for (auto& x : v)
                x = latency(random);
            for (double p : {0.0, 0.01, 0.25, 0.5, 0.9, 0.99, 0.999, 1.0}) {
                QCOMPARE(nearestRankPercentile(v, p), sortedRank(v, p));
            }
        }
    }

    void percentileOfNothingIsNotANumber() {
        QVERIFY(std::isnan(nearestRankPercentile({}, 0.5)));
        const LatencySummary s = LatencyWindow().summary(0);
        QCOMPARE(s.samples, std::size_t(0));
        QVERIFY(std::isnan(s.p50_s) && std::isnan(s.p99_s) && std::isnan(s.max_s));
    }

    void tiesAndTheExtremes() {
        const std::vector<double> v{3, 1, 2, 2, 2, 5};
        QCOMPARE(nearestRankPercentile(v, 0.5), 2.0);
        QCOMPARE(nearestRankPercentile(v, 1.0), 5.0);
        QCOMPARE(nearestRankPercentile(v, 0.0), 1.0);
    }

    void summaryIsOverTheLastTenSeconds() {
        LatencyWindow w;
        std::vector<double> kept;
        // 100 Hz for 30 s: the latency grows with time, so what is forgotten shows.
        for (int i = 0; i < 3000; ++i) {
            const std::int64_t at = static_cast<std::int64_t>(i) * kSecondNs / 100;
            const double latency = 1e-4 + i * 1e-7;
            w.add(at, latency);
            if (at >= 29'990'000'000 - 10 * kSecondNs)
                kept.push_back(latency);
        }
        const LatencySummary s = w.summary(29'990'000'000);
        QCOMPARE(s.samples, kept.size());
        QCOMPARE(s.p50_s, sortedRank(kept, 0.5));
        QCOMPARE(s.p99_s, sortedRank(kept, 0.99));
        QCOMPARE(s.max_s, *std::max_element(kept.begin(), kept.end()));
        // Nothing arrives for 11 s: nothing is left to summarise.
        QCOMPARE(w.summary(41 * kSecondNs).samples, std::size_t(0));
    }

    void boundedInCount() {
        LatencyWindow w;
        for (std::size_t i = 0; i < LatencyWindow::kMaxSamples + 500; ++i) {
            w.add(0, static_cast<double>(i));
        }
        QCOMPARE(w.size(), LatencyWindow::kMaxSamples);
        const LatencySummary s = w.summary(0);
        QCOMPARE(s.max_s, static_cast<double>(LatencyWindow::kMaxSamples + 499));
        w.clear();
        QCOMPARE(w.summary(0).samples, std::size_t(0));
    }
};

QTEST_GUILESS_MAIN(TestLatencyWindow)
#include "tst_LatencyWindow.moc"
