// Link statistics against analytic values: RFC 3550's jitter estimator on arrivals with a known
// alternating delay, RFC 6298's smoothed round trip, the robot clock's unwrapping.
#include "link/LinkStatistics.h"
#include "link/RobotClock.h"

#include <QtTest>

#include <cmath>

using namespace zmp::link;

class TestLinkStatistics : public QObject {
    Q_OBJECT
private slots:
    void jitterOfAnAlternatingDelayFollowsTheEstimatorsClosedForm() {
        // Frames sampled every 10 ms, delayed alternately by 0 and d: every |D| is d, so after
        // n differences J = d (1 - (15/16)^n).
        LinkStatisticsTracker t;
        const double d = 2e6; // ns
        const int frames = 40;
        for (int i = 0; i < frames; ++i) {
            const std::int64_t robotUs = 10000 * i;
            const auto arrival = static_cast<std::int64_t>(1e9 + 1000.0 * robotUs + (i % 2) * d);
            t.sensorFrame(arrival, robotUs);
        }
        const double expected = d * 1e-9 * (1 - std::pow(15.0 / 16.0, frames - 1));
        const LinkStatistics s = t.snapshot({}, 0);
        QVERIFY(std::fabs(s.arrivalJitterS - expected) < 1e-12);
        QCOMPARE(s.sensorFrames, std::uint64_t{frames});
    }

    void aSteadyLinkHasNoJitterWhateverItsDelay() {
        LinkStatisticsTracker t;
        for (int i = 0; i < 10; ++i) {
            t.sensorFrame(5'000'000'000 + 20'000'000LL * i, 20000LL * i); // 5 s of constant delay
        }
        QCOMPARE(t.snapshot({}, 0).arrivalJitterS, 0.0);
    }

    void ageIsMeasuredFromTheLastArrival() {
        LinkStatisticsTracker t;
        QVERIFY(!t.snapshot({}, 0).lastSensorFrameAgeS);
        t.sensorFrame(1'000'000'000, 0);
        QCOMPARE(*t.snapshot({}, 1'250'000'000).lastSensorFrameAgeS, 0.25);
        t.robotRestarted(); // the age survives a restart, only the jitter pair starts over
        QCOMPARE(*t.snapshot({}, 1'500'000'000).lastSensorFrameAgeS, 0.5);
    }

    void smoothedRoundTripUsesAGainOfOneEighth() {
        LinkStatisticsTracker t;
        t.roundTrip(8'000'000);
        QCOMPARE(*t.snapshot({}, 0).smoothedRoundTripS, 0.008);
        t.roundTrip(16'000'000);
        const LinkStatistics s = t.snapshot({}, 0);
        QCOMPARE(*s.roundTripS, 0.016);
        QVERIFY(std::fabs(*s.smoothedRoundTripS - 0.009) < 1e-15); // 8 + (16 - 8) / 8 ms
    }

    void countersAddUp() {
        LinkStatisticsTracker t;
        t.frameSent(25);
        t.frameSent(45);
        t.sendFailed();
        t.linkLost();
        t.reconnected();
        DecoderStats rx;
        rx.crcFailures = 3;
        const LinkStatistics s = t.snapshot(rx, 0);
        QCOMPARE(s.framesSent, std::uint64_t{2});
        QCOMPARE(s.bytesSent, std::uint64_t{70});
        QCOMPARE(s.sendFailures, std::uint64_t{1});
        QCOMPARE(s.linkLosses, std::uint32_t{1});
        QCOMPARE(s.reconnections, std::uint32_t{1});
        QCOMPARE(s.received.crcFailures, std::uint32_t{3});
    }

    void robotClockUnwrapsAcrossTwoToTheThirtyTwo() {
        RobotClock c;
        QCOMPARE(c.unwrap(4294967000u), std::int64_t{4294967000});
        QCOMPARE(c.unwrap(100u), std::int64_t{4294967396});        // 2^32 + 100
        QCOMPARE(c.unwrap(50u), std::int64_t{4294967346});         // a small step back stays back
        QCOMPARE(c.unwrap(4294967000u), std::int64_t{4294967000}); // and back over the wrap
        c.reset();
        QCOMPARE(c.unwrap(7u), std::int64_t{7});
    }
};

QTEST_APPLESS_MAIN(TestLinkStatistics)
#include "tst_LinkStatistics.moc"
