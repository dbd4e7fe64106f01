// Replay on the robot's clock (issue 14): a walk of the real simulator in lock-step, recorded by
// the live loop (its frames arrive far faster than the robot's time passes: a 2-step walk of
// about 6 s of robot time arrived in about 0.13 s), replays over the robot's seconds. Its
// timeline spans the first to the last sample's robot time stamp, a seek to a sample's robot
// time lands on that sample, the steps are marked at the robot time they began, and a 1x replay
// plays no sample stamped later than the wall time it has played. Oracle: the samples as
// SessionReader reads them in recording order, their robot_time_s column.
#include "session/ReplayCursor.h"
#include "session/ReplayPlayer.h"
#include "session/SessionReader.h"
#include "session/SessionTimeline.h"

#include "tst_RecordedWalk.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <memory>

using namespace zmp;
using namespace zmp::session;

Q_DECLARE_METATYPE(std::vector<zmp::session::LoopSample>)

class TestReplayRobotClock : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string path_;
    std::vector<LoopSample> samples_; // in recording order

private slots:
    void initTestCase() {
        qRegisterMetaType<std::vector<LoopSample>>();
        const QString path = dir_.filePath("lockstep.db");
        const QString failed = test::recordPlainWalk(path, 2);
        QVERIFY2(failed.isEmpty(), qPrintable(failed));
        path_ = path.toStdString();
        SessionReader reader(path_);
        samples_ = reader.samples();
        QVERIFY(samples_.size() > 500); // standing and two 2 s steps at 100 Hz
        for (std::size_t i = 1; i < samples_.size(); ++i) {
            QVERIFY(samples_[i].robotTime_s > samples_[i - 1].robotTime_s);
        }
    }

    // The timeline spans the robot's seconds, not the arrivals'.
    void spansTheRobotsTime() {
        SessionReader reader(path_);
        ReplayCursor cursor(reader);
        QCOMPARE(cursor.clock().kind(), ReplayClock::Kind::Robot);
        QCOMPARE(cursor.start_s(), samples_.front().robotTime_s);
        QCOMPARE(cursor.end_s(), samples_.back().robotTime_s);
        QVERIFY(cursor.end_s() - cursor.start_s() > 4.0); // two 2 s steps
    }

    // A seek to robot time t lands on the sample stamped t; between two samples, on the earlier.
    void seeksByRobotTime() {
        SessionReader reader(path_);
        ReplayCursor cursor(reader, 64); // small pages: seeks leave the page in hand
        for (std::size_t i = 0; i < samples_.size(); i += samples_.size() / 23) {
            cursor.seek(samples_[i].robotTime_s);
            QVERIFY(cursor.current());
            QCOMPARE(cursor.current()->period, samples_[i].period);
            if (i + 1 < samples_.size()) {
                cursor.seek(0.5 * (samples_[i].robotTime_s + samples_[i + 1].robotTime_s));
                QCOMPARE(cursor.current()->period, samples_[i].period);
            }
        }
        cursor.seek(samples_.back().robotTime_s + 100.0); // clamped to the end
        QCOMPARE(cursor.current()->period, samples_.back().period);
        QVERIFY(cursor.stepBack());
        QCOMPARE(cursor.position_s(), samples_[samples_.size() - 2].robotTime_s);
    }

    // Each step is marked at the robot time of its first walking sample.
    void marksStepsAtTheirRobotTime() {
        ReplayPlayer player(std::make_unique<SessionReader>(path_));
        std::vector<double> expected;
        int step = -1;
        for (const LoopSample& s : samples_) {
            if (s.state == LoopState::Walking && s.step != step) {
                step = s.step;
                expected.push_back(s.robotTime_s);
            }
        }
        std::vector<double> marked;
        for (const TimelineMark& m : player.timeline().marks) {
            if (m.kind == TimelineMark::Kind::Step) {
                marked.push_back(m.t_s);
            }
        }
        QCOMPARE(marked, expected);
        QCOMPARE(player.timeline().end_s - player.timeline().start_s,
                 samples_.back().robotTime_s - samples_.front().robotTime_s);
    }

    // At 1x, what has played is at most as far into the robot's time as the wall time played.
    void playsAtTheRobotsPace() {
        ReplayPlayer player(std::make_unique<SessionReader>(path_));
        QSignalSpy played(&player, &ReplayPlayer::samplesPlayed);
        double latest = samples_.front().robotTime_s;
        connect(&player, &ReplayPlayer::samplesPlayed, this,
                [&latest](const std::vector<LoopSample>& s) {
                    latest = std::max(latest, s.back().robotTime_s);
                });
        QElapsedTimer wall;
        wall.start();
        player.play();
        QTRY_VERIFY(latest > samples_.front().robotTime_s + 0.2);
        player.pause();
        const double wall_s = static_cast<double>(wall.nsecsElapsed()) / 1e9;
        QVERIFY2(latest - samples_.front().robotTime_s <= wall_s + 0.02,
                 qPrintable(QStringLiteral("%1 s of robot time played in %2 s")
                                .arg(latest - samples_.front().robotTime_s)
                                .arg(wall_s)));
        QVERIFY(!player.cursor().atEnd());
    }
};

QTEST_GUILESS_MAIN(TestReplayRobotClock)
#include "tst_ReplayRobotClock.moc"
