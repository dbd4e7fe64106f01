// Frames that cannot be the robot's (docs/protocol.md, "Plausibility window"): the window's
// rules on their own, then CRC-valid spoofed frames injected into a live in-process link next
// to core/link's robot side. Oracles: the rules as docs/protocol.md states them (sequence
// 1..50 ahead, robot time between half a period and n periods plus half a period after the
// last sensor frame n numbers back, 5 consistent frames re-anchor) and the robot side's own
// frames, every field a known function of their robot time (tst_LinkRobotSide.h).
#include "tst_LinkRobotSide.h"
#include "tst_Patience.h"

#include "link/InProcessTransport.h"
#include "link/Link.h"
#include "link/LinkStatisticsJson.h"
#include "link/PlausibilityWindow.h"

#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

#include <memory>
#include <optional>

using namespace zmp::link;
using zmp::link::test::RobotSide;

namespace {

constexpr std::chrono::microseconds kPeriod{10000};
constexpr std::uint32_t kPeriodUs = 10000;

/// A window anchored on a HELLO of sequence 100, with one sensor frame (101, 1 s) accepted.
PlausibilityWindow streaming() {
    PlausibilityWindow w;
    w.anchor(100, kPeriod);
    if (w.check(101, 1'000'000u)) {
        qFatal("the first sensor frame after the HELLO was refused");
    }
    return w;
}

bool accepted(PlausibilityWindow& w, std::uint16_t seq, std::optional<std::uint32_t> timeUs) {
    return !w.check(seq, timeUs).has_value();
}

/// A console Link and the robot's side (firmware/'s rules) joined in-process, the robot's bytes
/// written by the test too (a spoofer on the same channel).
struct LiveLink {
    explicit LiveLink(QObject* context) {
        auto pair = InProcessTransport::createPair();
        robotEnd = pair.second.get();
        robotTransport = std::move(pair.second);
        link = std::make_unique<Link>(std::move(pair.first));
        robot = std::make_unique<RobotSide>(
            [this](std::span<const std::uint8_t> b) { robotEnd->write(b); });
        QObject::connect(robotEnd, &Transport::bytesReceived, context,
                         [this](const QByteArray& bytes, qint64) {
                             robot->receive({reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                             static_cast<std::size_t>(bytes.size())});
                         });
        robotEnd->open();
    }
    /// Opens the console's end; true once the robot's HELLO was accepted.
    bool establish() {
        QSignalSpy established(link.get(), &Link::established);
        link->open();
        return established.wait(5000);
    }

    std::unique_ptr<Transport> robotTransport; ///< destroyed last: the others write into it
    InProcessTransport* robotEnd = nullptr;
    std::unique_ptr<Link> link;
    std::unique_ptr<RobotSide> robot;
};

} // namespace

class TestLinkPlausibility : public QObject {
    Q_OBJECT
private slots:
    void withoutARobotEveryFrameGoesToTheHandshake() {
        PlausibilityWindow w;
        QVERIFY(!w.anchored());
        QVERIFY(accepted(w, 9000, 5u));
        QVERIFY(accepted(w, 3, 0u));
        QCOMPARE(w.stats().outOfSequence, 0u);
    }

    void theRobotsOwnStreamPasses() {
        PlausibilityWindow w = streaming();
        std::uint32_t t = 1'000'000;
        for (std::uint16_t seq = 102; seq < 400; ++seq) {
            if (seq % 25 == 0) {
                QVERIFY(accepted(w, seq, std::nullopt)); // a heartbeat reply between frames
                continue;
            }
            t += kPeriodUs;
            QVERIFY2(accepted(w, seq, t), qPrintable(QString::number(seq)));
        }
        QCOMPARE(w.stats().outOfSequence + w.stats().outOfWindow, 0u);
    }

    void framesLostOnTheWayStillFollow() {
        PlausibilityWindow w = streaming();
        // 49 lost: 50 numbers and 50 periods on.
        QVERIFY(accepted(w, 151, 1'000'000u + 50 * kPeriodUs));
        QCOMPARE(w.stats().missing, 49u);
        // Half a period of jitter either way.
        QVERIFY(accepted(w, 152, 1'000'000u + 51 * kPeriodUs + kPeriodUs / 2 - 1));
        QVERIFY(accepted(w, 153, 1'000'000u + 52 * kPeriodUs));
    }

    void aFarSequenceIsRejected() {
        PlausibilityWindow w = streaming();
        QCOMPARE(w.check(152, 1'010'000u), std::optional(Rejection::OutOfSequence));   // 51 on
        QCOMPARE(w.check(101, 1'010'000u), std::optional(Rejection::OutOfSequence));   // again
        QCOMPARE(w.check(60000, 1'010'000u), std::optional(Rejection::OutOfSequence)); // behind
        QCOMPARE(w.check(40000, std::nullopt), std::optional(Rejection::OutOfSequence));
        QCOMPARE(w.stats().outOfSequence, 4u);
        QVERIFY(accepted(w, 102, 1'010'000u)); // the robot's next frame is not disturbed
    }

    void aRobotTimeOutOfItsWindowIsRejected() {
        PlausibilityWindow w = streaming();
        QCOMPARE(w.check(102, 61'000'000u), std::optional(Rejection::OutOfWindow));        // +60 s
        QCOMPARE(w.check(102, 1'000'000u - 3000u), std::optional(Rejection::OutOfWindow)); // back
        QCOMPARE(w.check(102, 1'000'000u), std::optional(Rejection::OutOfWindow)); // same time
        // One number on, two periods on: more time than frames.
        QCOMPARE(w.check(102, 1'000'000u + 2 * kPeriodUs), std::optional(Rejection::OutOfWindow));
        QCOMPARE(w.stats().outOfWindow, 4u);
        QCOMPARE(w.stats().outOfSequence, 0u);
        QVERIFY(accepted(w, 102, 1'010'000u));
    }

    void sequenceAndClockWrapAround() {
        PlausibilityWindow w;
        w.anchor(65534, kPeriod);
        QVERIFY(accepted(w, 65535, 0xFFFFFFFFu - 5000u));
        QVERIFY(accepted(w, 0, 0xFFFFFFFFu - 5000u + kPeriodUs)); // both wrapped
        QVERIFY(accepted(w, 1, 0xFFFFFFFFu - 5000u + 2 * kPeriodUs));
    }

    void aRobotRestartedWithoutHelloIsAdoptedAfterFiveConsistentFrames() {
        PlausibilityWindow w = streaming();
        // Its numbering and clock start again at 0.
        for (std::uint16_t i = 0; i < PlausibilityWindow::kReanchorRun - 1; ++i) {
            QCOMPARE(w.check(i, i * kPeriodUs), std::optional(Rejection::OutOfSequence));
        }
        QVERIFY(accepted(w, 4, 4 * kPeriodUs));
        QVERIFY(accepted(w, 5, 5 * kPeriodUs));
        QCOMPARE(w.stats().reanchors, 1u);
        QCOMPARE(w.stats().outOfSequence, 4u);
        QCOMPARE(w.stats().rewinds, 1u); // behind the last accepted frame: counting again
        QCOMPARE(w.stats().missing, 0u);
    }

    void anOutageLongerThanTheWindowCountsTheFramesLost() {
        PlausibilityWindow w = streaming(); // 101 accepted
        // 102..299 never arrive (2 s); 300.. are the robot's, adopted after five.
        for (std::uint16_t seq = 300; seq < 305; ++seq) {
            w.check(seq, 1'000'000u + (seq - 101u) * kPeriodUs);
        }
        QCOMPARE(w.stats().reanchors, 1u);
        QCOMPARE(w.stats().missing, 198u); // 102..299
        QCOMPARE(w.stats().rewinds, 0u);
        QVERIFY(accepted(w, 305, 1'000'000u + 204 * kPeriodUs));
        QCOMPARE(w.stats().missing, 198u);
    }

    void aSpooferCannotTakeOverWhileTheRobotStreams() {
        PlausibilityWindow w = streaming();
        // A consistent run of its own, interleaved with the robot's frames.
        std::uint32_t t = 1'000'000;
        for (int i = 0; i < 20; ++i) {
            QVERIFY(
                !accepted(w, static_cast<std::uint16_t>(30000 + i), 90'000'000u + i * kPeriodUs));
            t += kPeriodUs;
            QVERIFY(accepted(w, static_cast<std::uint16_t>(102 + i), t));
        }
        QCOMPARE(w.stats().reanchors, 0u);
        QCOMPARE(w.stats().outOfSequence, 20u);
    }

    void aHelloReanchors() {
        PlausibilityWindow w = streaming();
        w.anchor(7, kPeriod);
        QVERIFY(accepted(w, 8, 5u)); // any time: the robot restarted
        QVERIFY(accepted(w, 9, 5u + kPeriodUs));
        QCOMPARE(w.check(102, 1'010'000u), std::optional(Rejection::OutOfSequence));
    }

    // Rejected frames feed nothing, the watchdog included: a robot gone silent is lost even
    // while implausible frames keep coming.
    void implausibleFramesDoNotKeepASilentLinkAlive() {
        LiveLink live(this);
        QVERIFY(live.establish());
        Link& link = *live.link;
        RobotSide& robot = *live.robot;
        InProcessTransport* robotEnd = live.robotEnd;
        std::optional<std::uint16_t> last;
        for (int i = 0; i < 3; ++i) {
            last = robot.sendOne();
        }
        QVERIFY(last);
        QSignalSpy lost(&link, &Link::linkLost);
        // Every 5 ms a CRC-valid sensor frame 1000 sequence numbers on from the previous one:
        // never plausible, never a consistent run.
        std::uint16_t seq = *last;
        const auto spoof = [&] {
            seq = static_cast<std::uint16_t>(seq + 1000);
            Encoder e(seq);
            robotEnd->write(e.encode(test::frameAt(robot.robotTimeUs)).bytes());
        };
        // The first at once, then every 5 ms until the link is lost.
        QTimer spoofer;
        connect(&spoofer, &QTimer::timeout, this, spoof);
        spoof();
        spoofer.start(5);
        QTRY_VERIFY_WITH_TIMEOUT(link.statistics().implausible.outOfSequence >= 1,
                                 zmp::test::kPatienceMs);
        QVERIFY(lost.count() > 0 || lost.wait(zmp::test::kPatienceMs));
        spoofer.stop();
        QCOMPARE(link.statistics().implausible.reanchors, 0u);
    }

    // The fault (issue 12): CRC-valid spoofed frames, a fall bit with a far sequence and a robot
    // time far ahead, reached the loop as the robot's and could end a walk as "fell" or jump the
    // gait clock.
    void spoofedFramesAreCountedAndNeverDelivered() {
        LiveLink live(this);
        QVERIFY(live.establish());
        Link& link = *live.link;
        RobotSide& robot = *live.robot;
        InProcessTransport* robotEnd = live.robotEnd;

        std::vector<ReceivedSensorFrame> delivered;
        connect(&link, &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) { delivered.push_back(f); });
        QSignalSpy rejected(&link, &Link::frameRejected);
        QSignalSpy errors(&link, &Link::errorReported);
        QSignalSpy lost(&link, &Link::linkLost);

        for (int i = 0; i < 5; ++i) {
            robot.sendOne();
        }
        QTRY_COMPARE(delivered.size(), std::size_t{5});
        const std::uint16_t last = delivered.back().seq;

        // The spoofer's own encoder: CRC-valid frames with sequence numbers of its choosing.
        SensorFrame fall = test::frameAt(robot.robotTimeUs);
        fall.status = Fallen;
        Encoder far(static_cast<std::uint16_t>(last + 1000));
        robotEnd->write(far.encode(fall).bytes());
        Encoder next(static_cast<std::uint16_t>(last + 1));
        SensorFrame ahead = test::frameAt(robot.robotTimeUs + 60'000'000u);
        robotEnd->write(next.encode(ahead).bytes());
        SensorFrame behind = test::frameAt(robot.robotTimeUs - 5 * kPeriodUs);
        Encoder nextAgain(static_cast<std::uint16_t>(last + 1));
        robotEnd->write(nextAgain.encode(behind).bytes());
        Encoder farError(static_cast<std::uint16_t>(last + 30000));
        robotEnd->write(
            farError.encode(ErrorReport{ErrorCode::Other, 0, 0, "fell: spoofed"}).bytes());

        std::optional<std::uint16_t> lastGenuine;
        for (int i = 0; i < 5; ++i) {
            lastGenuine = robot.sendOne();
        }
        QVERIFY(lastGenuine);
        QTRY_VERIFY(!delivered.empty() && delivered.back().seq == *lastGenuine);
        QCOMPARE(errors.size(), 0); // the spoofed "fell" report
        for (std::size_t i = 0; i < delivered.size(); ++i) {
            QVERIFY(!delivered[i].frame.has(Fallen));
            QVERIFY(test::isIntact(delivered[i].frame));
            if (i > 0) { // the gait clock never jumped
                QCOMPARE(delivered[i].robotTimeUs - delivered[i - 1].robotTimeUs,
                         std::int64_t{kPeriodUs});
            }
        }
        QCOMPARE(delivered.size(), std::size_t{10});
        QCOMPARE(lost.size(), 0);
        QCOMPARE(rejected.size(), 4);
        QCOMPARE(rejected.at(0).at(1).value<Rejection>(), Rejection::OutOfSequence);
        QCOMPARE(rejected.at(1).at(1).value<Rejection>(), Rejection::OutOfWindow);

        const LinkStatistics st = link.statistics();
        QCOMPARE(st.implausible.outOfSequence, 2u);
        QCOMPARE(st.implausible.outOfWindow, 2u);
        QCOMPARE(st.sensorFrames, std::uint64_t{10});
        const QJsonObject json = toJson(st);
        QCOMPARE(json.value("out_of_sequence").toInteger(), 2);
        QCOMPARE(json.value("out_of_window").toInteger(), 2);
        QCOMPARE(json.value("crc_errors").toInteger(), 0);
        // The robot lost nothing: the spoofer's sequence numbers are not the robot's gaps.
        QCOMPARE(json.value("seq_gaps").toInteger(), 0);
        QCOMPARE(json.value("seq_rewinds").toInteger(), 0);
        QCOMPARE(json.value("frames_in").toInteger(), qint64(st.received.frames));
        QVERIFY(json.value("round_trip_s").isNull() || json.value("round_trip_s").isDouble());
    }
};

QTEST_GUILESS_MAIN(TestLinkPlausibility)
#include "tst_LinkPlausibility.moc"
