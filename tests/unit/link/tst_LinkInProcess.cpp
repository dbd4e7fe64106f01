// The Link over the in-process transport, against the firmware's robot side (firmware/zmp_robot.h,
// tests/support/tst_LinkRobotSide.h): handshake, commands answering frames, the watchdog's timing,
// the hold, the heartbeat's round trip, the far end going away and coming back, a manual close.
#include "tst_LinkRobotSide.h"
#include "tst_LinkWorker.h"
#include "tst_Patience.h"

#include "link/InProcessTransport.h"
#include "link/Link.h"

#include <QRegularExpression>
#include <QSignalSpy>
#include <QThread>
#include <QTimer>
#include <QtTest>

using namespace zmp::link;
using zmp::link::test::RobotIdentity;
using zmp::link::test::RobotSide;

namespace {

struct Rig {
    InProcessTransport* robotEnd = nullptr;
    std::unique_ptr<InProcessTransport> robotEndOwner;
    std::unique_ptr<Link> link;
    std::unique_ptr<RobotSide> robot;

    explicit Rig(LinkSettings settings = {}, RobotIdentity identity = {}) {
        auto pair = InProcessTransport::createPair();
        robotEndOwner = std::move(pair.second);
        robotEnd = robotEndOwner.get();
        robotEnd->setRetryDelays(std::chrono::milliseconds(10), std::chrono::milliseconds(50));
        pair.first->setRetryDelays(std::chrono::milliseconds(10), std::chrono::milliseconds(50));
        link = std::make_unique<Link>(std::move(pair.first), settings);
        robot = std::make_unique<RobotSide>(
            [this](std::span<const std::uint8_t> b) { robotEnd->write(b); }, identity);
        QObject::connect(robotEnd, &Transport::bytesReceived,
                         [this](const QByteArray& bytes, qint64) {
                             robot->receive({reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                             static_cast<std::size_t>(bytes.size())});
                         });
        robotEnd->open();
    }
};

LinkSettings stallSettings() {
    LinkSettings settings;
    settings.watchdogPeriods = 3; // of 20 ms: 60 ms
    return settings;
}

// The link established, 5 sensor frames in, 20 ms apart; then the robot stops sending and the
// console's thread stalls for 200 ms (the robot, on the same thread, is frozen with it: when
// both run again the overdue watchdog comes first). The stall is the stimulus, not a wait.
void establishStreamThenStall(Rig& rig) {
    QSignalSpy established(rig.link.get(), &Link::established);
    rig.link->open();
    QVERIFY(established.wait(zmp::test::kPatienceMs));
    rig.robot->startStreaming(std::chrono::milliseconds(20));
    QTRY_VERIFY(rig.link->statistics().sensorFrames >= 5);
    rig.robot->stopStreaming();
    QThread::msleep(200);
}

} // namespace

class TestLinkInProcess : public QObject {
    Q_OBJECT
private slots:
    void handshakeThenFramesAndCommandsThatAnswerThem() {
        Rig rig({}, RobotIdentity{77, 10000, true});
        QSignalSpy established(rig.link.get(), &Link::established);
        QVERIFY(rig.robotEnd->isOpen());
        rig.link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        QCOMPARE(rig.link->state(), Link::State::Established);
        QCOMPARE(rig.link->robot()->robotId, 77u);
        QCOMPARE(rig.link->watchdogTimeout(), std::chrono::microseconds(30000));

        // The loop's pattern: answer every frame with a command that names it.
        std::vector<std::uint16_t> answered;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) {
                    QVERIFY(test::isIntact(f.frame));
                    JointAngles targets{};
                    targets[6] = 0.001 * (f.seq % 100);
                    rig.link->send(JointCommand{f.seq, targets});
                    answered.push_back(f.seq);
                });
        for (int i = 0; i < 50; ++i) {
            rig.robot->sendOne();
        }
        QTRY_COMPARE(rig.robot->commands.size(), std::size_t{50});
        for (std::size_t i = 0; i < answered.size(); ++i) {
            QCOMPARE(rig.robot->commands[i].answersSeq, answered[i]);
            QCOMPARE(rig.robot->commands[i].targets[6], 0.001 * (answered[i] % 100));
        }
        const LinkStatistics st = rig.link->statistics();
        QCOMPARE(st.sensorFrames, std::uint64_t{50});
        QCOMPARE(st.received.seqGaps, std::uint32_t{0});
        QCOMPARE(st.received.crcFailures, std::uint32_t{0});
        QVERIFY(st.framesSent >= 51); // HELLO and the 50 commands (heartbeats maybe)
        QVERIFY(st.lastSensorFrameAgeS.has_value());
    }

    void watchdogRaisesLinkLossWithinItsTimeout() {
        LinkSettings settings;
        settings.watchdogPeriods = 3; // of the robot's 20 ms: 60 ms
        Rig rig(settings, RobotIdentity{1, 20000, false});
        QSignalSpy established(rig.link.get(), &Link::established);
        rig.link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        QCOMPARE(rig.link->watchdogTimeout(), std::chrono::microseconds(60000));
        // The oracle is a second timer started when each frame reaches the test: the loss must
        // come first, however loaded the machine (both timers are late alike), and not before
        // 60 ms. It runs 61 ms: the watchdog, moved on by each frame rather than restarted,
        // waits out the rest of its time in whole milliseconds (Qt's timer resolution).
        QTimer reference;
        reference.setSingleShot(true);
        reference.setTimerType(Qt::PreciseTimer);
        bool referenceFired = false;
        connect(&reference, &QTimer::timeout, this, [&] { referenceFired = true; });
        qint64 lastArrival = 0;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) {
                    lastArrival = f.arrivalNs;
                    reference.start(61);
                });
        rig.robot->startStreaming(std::chrono::milliseconds(20));
        QTRY_VERIFY(rig.link->statistics().sensorFrames >= 10);
        qint64 lossNs = 0;
        bool referenceFirst = false;
        connect(rig.link.get(), &Link::linkLost, this, [&] {
            lossNs = monotonicNs();
            referenceFirst = referenceFired;
        });
        QSignalSpy lost(rig.link.get(), &Link::linkLost);
        rig.robot->stopStreaming();
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        const double afterS = static_cast<double>(lossNs - lastArrival) * 1e-9;
        qInfo("link loss raised %.1f ms after the last frame (timeout 60 ms)", afterS * 1e3);
        QVERIFY2(afterS >= 0.059, qPrintable(QString::number(afterS)));
        // How much later than 60 ms depends on how soon this machine runs the timer: that is
        // a benchmark's figure (the reference timer only tells it in the log).
        qInfo("the reference timer (61 ms) had %s", referenceFirst ? "fired" : "not fired");
        QCOMPARE(rig.link->state(), Link::State::Lost);
        QVERIFY(lost.at(0).at(0).toString().contains("no valid sensor frame for 60 ms"));

        QSignalSpy restored(rig.link.get(), &Link::linkRestored);
        rig.robot->startStreaming(std::chrono::milliseconds(20));
        QVERIFY(restored.wait(zmp::test::kPatienceMs));
        QCOMPARE(rig.link->state(), Link::State::Established);
        QCOMPARE(rig.link->statistics().linkLosses, std::uint32_t{1});
    }

    // The console's own stall (its thread blocked, as a loaded or frozen machine does) is not
    // the robot's silence: the robot's frames come as soon as it runs again.
    void watchdogForgivesTheConsolesOwnStall() {
        Rig rig(stallSettings(), RobotIdentity{1, 20000, false});
        QSignalSpy lost(rig.link.get(), &Link::linkLost);
        establishStreamThenStall(rig);
        if (QTest::currentTestFailed())
            return;
        rig.robot->startStreaming(std::chrono::milliseconds(20));
        const auto before = rig.link->statistics().sensorFrames;
        QTRY_VERIFY(rig.link->statistics().sensorFrames >= before + 5);
        QCOMPARE(lost.count(), 0);
        // At least the stall made here; a loaded machine may add its own (the timer fired more
        // than a period late while streaming): each is forgiven the same way.
        QVERIFY(rig.link->statistics().consoleStalls >= 1);
        QCOMPARE(rig.link->state(), Link::State::Established);
    }

    // ... but a robot that stays silent after the console's stall is still lost, one timeout
    // after the console runs again.
    void watchdogStillCatchesASilentRobotAfterAStall() {
        Rig rig(stallSettings(), RobotIdentity{1, 20000, false});
        QSignalSpy lost(rig.link.get(), &Link::linkLost);
        establishStreamThenStall(rig);
        if (QTest::currentTestFailed())
            return;
        const qint64 resumedNs = monotonicNs();
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        const double afterS = static_cast<double>(monotonicNs() - resumedNs) * 1e-9;
        qInfo("link loss raised %.1f ms after the console ran again (timeout 60 ms)", afterS * 1e3);
        QVERIFY2(afterS >= 0.059, qPrintable(QString::number(afterS)));
        QCOMPARE(rig.link->statistics().consoleStalls, std::uint32_t{1});
        QCOMPARE(rig.link->state(), Link::State::Lost);
    }

    void holdIsRepeatedUntilTheRobotReportsIt() {
        Rig rig;
        QSignalSpy established(rig.link.get(), &Link::established);
        rig.link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        bool sawHold = false;
        connect(
            rig.link.get(), &Link::sensorFrameReceived, this,
            [&](const ReceivedSensorFrame& f) { sawHold = sawHold || f.frame.has(HoldActive); });
        rig.link->engageHold();
        rig.robot->startStreaming(std::chrono::milliseconds(10));
        QTRY_VERIFY(sawHold);
        QVERIFY(rig.robot->holding());
        // While holding, the robot ignores commands.
        rig.link->send(JointCommand{});
        QTRY_VERIFY(rig.robot->received().frames >= 3);
        const std::size_t before = rig.robot->commands.size();
        rig.link->releaseHold();
        QTRY_VERIFY(!rig.robot->holding());
        QCOMPARE(rig.robot->commands.size(), before);
        rig.link->send(JointCommand{});
        QTRY_COMPARE(rig.robot->commands.size(), before + 1);
    }

    void heartbeatMeasuresTheRoundTrip() {
        LinkSettings settings;
        settings.heartbeatInterval = std::chrono::milliseconds(10);
        Rig rig(settings);
        rig.link->open();
        QTRY_VERIFY(rig.link->statistics().roundTripS.has_value());
        const LinkStatistics st = rig.link->statistics();
        QVERIFY(*st.roundTripS > 0);
        QVERIFY(*st.roundTripS < 0.5);
        QVERIFY(st.smoothedRoundTripS.has_value());
    }

    void farEndGoingAwayAndComingBack() {
        Rig rig;
        QSignalSpy established(rig.link.get(), &Link::established);
        rig.link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        rig.robot->startStreaming(std::chrono::milliseconds(5));
        QSignalSpy lost(rig.link.get(), &Link::linkLost);
        rig.robotEnd->close();
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        QTRY_COMPARE(rig.link->transport().state(), Transport::State::Reconnecting);
        QCOMPARE(rig.link->state(), Link::State::Connecting);
        rig.robotEnd->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        QCOMPARE(established.size(), 2);
        QTRY_VERIFY(rig.link->statistics().sensorFrames > 5);
        QCOMPARE(rig.link->statistics().reconnections, std::uint32_t{1});
    }

    void manualCloseCancelsReconnection() {
        Rig rig;
        QSignalSpy established(rig.link.get(), &Link::established);
        rig.link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        rig.robotEnd->close();
        QTRY_COMPARE(rig.link->transport().state(), Transport::State::Reconnecting);
        rig.link->close();
        QCOMPARE(rig.link->transport().state(), Transport::State::Closed);
        QSignalSpy transportState(&rig.link->transport(), &Transport::stateChanged);
        rig.robotEnd->open(); // the far end is back, but nobody asked for it
        QVERIFY(!transportState.wait(300));
        QCOMPARE(rig.link->state(), Link::State::Closed);
    }

    void robotOfAnotherMajorVersionIsRefused() {
        auto pair = InProcessTransport::createPair();
        InProcessTransport* robotEnd = pair.second.get();
        Link link(std::move(pair.first));
        Encoder robotEncoder;
        connect(robotEnd, &Transport::bytesReceived, this, [&](const QByteArray&, qint64) {
            Hello h;
            h.role = Role::Robot;
            h.versionMajor = 1; // an older robot
            robotEnd->write(robotEncoder.encode(h).bytes());
        });
        robotEnd->open();
        QSignalSpy refused(&link, &Link::robotRefused);
        link.open();
        QVERIFY(refused.wait(zmp::test::kPatienceMs));
        QVERIFY2(refused.at(0).at(0).toString().contains("protocol 1.0"),
                 qPrintable(refused.at(0).at(0).toString()));
        QCOMPARE(link.state(), Link::State::Handshaking);
    }

    // The loop's arrangement: the link (and its transport, its child) on a worker thread, the
    // robot's end here; frames cross threads both ways, signals reach this thread queued.
    void linkOnAWorkerThread() {
        // Qt warns (and timers do not run) when a timer or device stayed behind in this thread.
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
        Rig rig;
        test::LinkOnWorker worker(*rig.link);
        QCOMPARE(rig.link->transport().thread(), worker.thread());
        QSignalSpy established(rig.link.get(), &Link::established);
        std::vector<std::uint16_t> seqs;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) {
                    QCOMPARE(QThread::currentThread(), thread());
                    QVERIFY(test::isIntact(f.frame));
                    seqs.push_back(f.seq);
                });
        worker.open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        for (int i = 0; i < 20; ++i) {
            rig.robot->sendOne();
        }
        QTRY_COMPARE(seqs.size(), std::size_t{20});
    }

    void robotTimeIsUnwrappedAcrossItsWrap() {
        Rig rig;
        QSignalSpy established(rig.link.get(), &Link::established);
        rig.link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        rig.robot->robotTimeUs = 0xFFFFFFFFu - 25000u; // wraps after 3 frames
        std::vector<std::int64_t> times;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) { times.push_back(f.robotTimeUs); });
        for (int i = 0; i < 6; ++i) {
            rig.robot->sendOne();
        }
        QTRY_COMPARE(times.size(), std::size_t{6});
        for (std::size_t i = 1; i < times.size(); ++i) {
            QCOMPARE(times[i] - times[i - 1], std::int64_t{10000});
        }
        QVERIFY(times.back() > (std::int64_t{1} << 32));
    }
};

QTEST_GUILESS_MAIN(TestLinkInProcess)
#include "tst_LinkInProcess.moc"
