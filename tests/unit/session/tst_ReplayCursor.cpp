// The replay's time cursor and player (issue 14) over a real session file written by
// SessionWriter: a seek lands on the last sample at or before the time asked, playing forward
// hands every sample exactly once and in order, stepping moves one control period either way,
// across the cursor's page boundaries (a small page), and the player's speed stays within
// 0.1x..100x. The replay runs on the robot's clock: sample i is stamped 12.5 + 0.01 i s of robot
// time (testdata), the time timeOf(i) computes here; a recording without robot time stamps
// replays on arrival time (sample i arrives at kFirstArrival_ns + i * kPeriod_ns) and says so.
#include "session/ReplayCursor.h"
#include "session/ReplayPlayer.h"
#include "session/SessionTimeline.h"
#include "session/SessionWriter.h"

#include "tst_SessionTestData.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace zmp::session;
namespace td = zmp::session::testdata;

Q_DECLARE_METATYPE(std::vector<zmp::session::LoopSample>)
Q_DECLARE_METATYPE(std::vector<zmp::session::SessionEvent>)

namespace {

constexpr int kSamples = 1000;
constexpr double kPeriod_s = td::kPeriod_ns / 1e9;

// Robot time of sample i: the replay's time.
double timeOf(int i) {
    return td::sample(i).robotTime_s;
}

int indexOf(const LoopSample& s) {
    return static_cast<int>((s.arrival_ns - td::kFirstArrival_ns) / td::kPeriod_ns);
}

void writeSession(const QString& path) {
    SessionMetadata m;
    m.robotId = "sim";
    SessionWriter writer(path.toStdString(), m);
    std::vector<LoopSample> samples;
    for (int i = 0; i < kSamples; ++i) {
        LoopSample s = td::sample(i);
        s.state = LoopState::Walking;
        s.step = 1 + i / 100; // 10 steps
        samples.push_back(s);
    }
    SessionEvent fall;
    fall.kind = SessionEvent::Kind::State;
    fall.time_ns = td::kFirstArrival_ns + 500 * td::kPeriod_ns;
    fall.text = "walking -> holding: the robot fell";
    SessionEvent edit;
    edit.kind = SessionEvent::Kind::Parameter;
    edit.time_ns = td::kFirstArrival_ns + 250 * td::kPeriod_ns;
    edit.text = R"({"alpha": 0.2})";
    const std::vector<SessionEvent> events{edit, fall};
    writer.write(samples, events);
    writer.close("fell");
}

} // namespace

class TestReplayCursor : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString path_;

private slots:
    void initTestCase() {
        qRegisterMetaType<std::vector<LoopSample>>();
        qRegisterMetaType<std::vector<SessionEvent>>();
        path_ = dir_.filePath("walk.db");
        writeSession(path_);
    }

    void spansTheSamples() {
        SessionReader reader(path_.toStdString());
        ReplayCursor cursor(reader, 16);
        QCOMPARE(cursor.clock().kind(), ReplayClock::Kind::Robot);
        QCOMPARE(cursor.start_s(), timeOf(0));
        QCOMPARE(cursor.end_s(), timeOf(kSamples - 1));
        QVERIFY(cursor.current());
        QCOMPARE(indexOf(*cursor.current()), 0);
    }

    void seekLandsOnTheLastSampleAtOrBeforeTheTime_data() {
        QTest::addColumn<double>("t");
        QTest::addColumn<int>("expected");
        QTest::newRow("start") << timeOf(0) << 0;
        QTest::newRow("between") << timeOf(417) + 0.4 * kPeriod_s << 417;
        QTest::newRow("exactly") << timeOf(733) << 733;
        QTest::newRow("before the start: clamped") << -5.0 << 0;
        QTest::newRow("after the end: clamped") << 1e6 << kSamples - 1;
        QTest::newRow("back again") << timeOf(3) + 0.9 * kPeriod_s << 3;
    }
    void seekLandsOnTheLastSampleAtOrBeforeTheTime() {
        QFETCH(double, t);
        QFETCH(int, expected);
        SessionReader reader(path_.toStdString());
        ReplayCursor cursor(reader, 16);
        cursor.seek(timeOf(900)); // from elsewhere, outside the first page
        cursor.seek(t);
        QVERIFY(cursor.current());
        QCOMPARE(indexOf(*cursor.current()), expected);
        // The sample is the file's: every field (the test data's own comparison).
        LoopSample want = td::sample(expected);
        want.state = LoopState::Walking;
        want.step = 1 + expected / 100;
        const QString difference = td::difference(*cursor.current(), want);
        QVERIFY2(difference.isEmpty(), qPrintable(difference));
    }

    void playingForwardHandsEverySampleOnceInOrder() {
        SessionReader reader(path_.toStdString());
        ReplayCursor cursor(reader, 16); // 1000 samples: many pages
        cursor.seek(timeOf(10));
        std::vector<int> got;
        for (double t = timeOf(10); t < timeOf(kSamples + 5); t += 0.037) {
            cursor.advanceTo(t, [&got](const LoopSample& s) { got.push_back(indexOf(s)); });
        }
        QCOMPARE(static_cast<int>(got.size()), kSamples - 11);
        for (std::size_t k = 0; k < got.size(); ++k) {
            QCOMPARE(got[k], 11 + static_cast<int>(k));
        }
        QVERIFY(cursor.atEnd());
    }

    void stepsOneControlPeriodEitherWayAcrossPages() {
        SessionReader reader(path_.toStdString());
        ReplayCursor cursor(reader, 16);
        cursor.seek(timeOf(500));
        for (int i = 501; i <= 560; ++i) {
            QVERIFY(cursor.stepForward());
            QCOMPARE(indexOf(*cursor.current()), i);
            QCOMPARE(cursor.position_s(), timeOf(i));
        }
        for (int i = 559; i >= 440; --i) {
            QVERIFY(cursor.stepBack());
            QCOMPARE(indexOf(*cursor.current()), i);
        }
        cursor.seek(timeOf(0));
        QVERIFY(!cursor.stepBack());
        cursor.seek(timeOf(kSamples - 1));
        QVERIFY(!cursor.stepForward());
    }

    void historyIsTheWindowUpToThePosition() {
        SessionReader reader(path_.toStdString());
        ReplayCursor cursor(reader, 16);
        cursor.seek(timeOf(600));
        const auto h = cursor.history(1.0, 10000); // 1 s: samples 500..600
        QCOMPARE(static_cast<int>(h.size()), 101);
        QCOMPARE(indexOf(h.front()), 500);
        QCOMPARE(indexOf(h.back()), 600);
        QCOMPARE(static_cast<int>(cursor.history(1.0, 20).size()), 20); // the limit, newest kept
        QCOMPARE(indexOf(cursor.history(1.0, 20).back()), 600);
    }

    void theTimelineMarksStepsFallsAndParameterChanges() {
        SessionReader reader(path_.toStdString());
        const SessionTimeline t = readTimeline(reader, ReplayClock(reader));
        int steps = 0;
        bool fall = false;
        bool parameter = false;
        for (const TimelineMark& m : t.marks) {
            steps += m.kind == TimelineMark::Kind::Step;
            if (m.kind == TimelineMark::Kind::Step)
                QCOMPARE(m.t_s, timeOf(100 * (steps - 1)));
            fall = fall || (m.kind == TimelineMark::Kind::Fall && m.t_s == timeOf(500));
            parameter =
                parameter || (m.kind == TimelineMark::Kind::Parameter && m.t_s == timeOf(250));
        }
        QCOMPARE(steps, 10);
        QVERIFY(fall);
        QVERIFY(parameter);
    }

    // No robot time stamps (0 throughout): the replay runs on arrival time, and says so.
    void withoutRobotTimeItReplaysOnArrivalTime() {
        const QString path = dir_.filePath("no-robot-time.db");
        {
            SessionWriter writer(path.toStdString(), {});
            std::vector<LoopSample> samples;
            for (int i = 0; i < 100; ++i) {
                LoopSample s = td::sample(i);
                s.robotTime_s = 0;
                samples.push_back(s);
            }
            writer.write(samples, {});
            writer.close("walked");
        }
        SessionReader reader(path.toStdString());
        ReplayCursor cursor(reader, 16);
        QCOMPARE(cursor.clock().kind(), ReplayClock::Kind::Arrival);
        QVERIFY(QString::fromStdString(cursor.clock().explanation()).contains("arrival time"));
        QCOMPARE(cursor.start_s(), 0.0);
        QCOMPARE(cursor.end_s(), 99 * kPeriod_s);
        cursor.seek(42 * kPeriod_s + 0.3 * kPeriod_s);
        QCOMPARE(indexOf(*cursor.current()), 42);
    }

    void thePlayerPlaysToTheEndAndKeepsItsSpeedInRange() {
        ReplayPlayer player(std::make_unique<SessionReader>(path_.toStdString()));
        QVERIFY(!player.setSpeed(0.05));
        QVERIFY(!player.setSpeed(101));
        QVERIFY(!player.setSpeed(std::nan("")));
        QCOMPARE(player.speed(), 1.0);
        QVERIFY(player.setSpeed(100)); // 10 s of walk in ~0.1 s of wall time
        QSignalSpy finished(&player, &ReplayPlayer::finished);
        QSignalSpy events(&player, &ReplayPlayer::eventsPlayed);
        int next = 1; // the player starts at sample 0, which is current, not played
        bool inOrder = true;
        connect(&player, &ReplayPlayer::samplesPlayed, this,
                [&](const std::vector<LoopSample>& samples) {
                    for (const LoopSample& s : samples)
                        inOrder = inOrder && indexOf(s) == next++;
                });
        player.play();
        QVERIFY(player.playing());
        QVERIFY(finished.wait(30000));
        QVERIFY(!player.playing());
        QVERIFY(inOrder);
        QCOMPARE(next, kSamples);
        int played = 0;
        for (const auto& call : events)
            played += static_cast<int>(call.at(0).value<std::vector<SessionEvent>>().size());
        QCOMPARE(played, 2);

        // Stepping back and forth while paused, and a seek: repositioned each jump.
        QSignalSpy jumped(&player, &ReplayPlayer::repositioned);
        player.seek(timeOf(300));
        player.stepBack();
        QCOMPARE(indexOf(*player.cursor().current()), 299);
        player.stepForward();
        QCOMPARE(indexOf(*player.cursor().current()), 300);
        QCOMPARE(jumped.size(), 2);
    }
};

QTEST_GUILESS_MAIN(TestReplayCursor)
#include "tst_ReplayCursor.moc"
