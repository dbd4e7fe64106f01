// A recorded session replayed in the console (issue 14), offscreen: the replay window says it is
// a replay and has no robot controls; Play at 100x feeds the plots' history to the session's end
// and the event log with the recorded events and each step's indexes; a click on the timeline
// seeks; the period buttons step one sample either way; File > Recent sessions remembers it;
// zmp-console --replay refuses the robot's options and a file that is no session. Oracle: the
// session is written here (SessionWriter, a real file): sample i arrives i periods after the
// first, so the sample shown at time t is floor(t / period).
#include "RecentSessions.h"
#include "ReplayWindow.h"

#include "robot/DescriptionLoader.h"
#include "session/ReplayPlayer.h"
#include "session/SessionWriter.h"
#include "widgets/EventLog.h"
#include "widgets/ReplayBar.h"
#include "widgets/ReplayTimeline.h"
#include "widgets/WalkControls.h"

#include "tst_ProgramRun.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace zmp;

namespace {

constexpr int kSamples = 1000; // 10 s at 100 Hz
constexpr std::int64_t kPeriod_ns = 10'000'000;
constexpr std::int64_t kFirst_ns = 7'000'000'000;

void writeWalk(const QString& path) {
    session::SessionMetadata m;
    m.robotId = "sim";
    session::SessionWriter writer(path.toStdString(), m);
    std::vector<session::LoopSample> samples;
    for (int i = 0; i < kSamples; ++i) {
        session::LoopSample s;
        s.period = static_cast<std::uint64_t>(i);
        s.arrival_ns = kFirst_ns + i * kPeriod_ns;
        s.robotTime_s = 3.0 + i * 0.01;
        s.state = i < 100 ? session::LoopState::Standing : session::LoopState::Walking;
        s.step = i < 100 ? 0 : 1 + (i - 100) / 200; // steps 1..5
        s.phase = session::SupportPhase::Single;
        s.xZmp_m = 0.01 * std::sin(0.05 * i);
        s.xZmpRef_m = 0.01 * std::sin(0.05 * i + 0.1);
        s.thetaTorso_rad = 0.02;
        samples.push_back(s);
    }
    session::SessionEvent fall;
    fall.kind = session::SessionEvent::Kind::State;
    fall.time_ns = kFirst_ns + 950 * kPeriod_ns;
    fall.text = "walking -> holding: the robot fell";
    const std::vector<session::SessionEvent> events{fall};
    writer.write(samples, events);
    writer.close("fell");
}

int indexOf(const session::LoopSample& s) {
    return static_cast<int>((s.arrival_ns - kFirst_ns) / kPeriod_ns);
}

QPushButton* button(QWidget& w, const char* name) {
    return w.findChild<QPushButton*>(QString::fromLatin1(name));
}

} // namespace

class TestReplayWindow : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString path_;

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        path_ = dir_.filePath("walk.db");
        writeWalk(path_);
    }

    void saysItIsAReplayAndHasNoRobotControls() {
        app::ReplayWindow window(path_, robot::paperRobot());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("REPLAY")));
        auto* banner = window.findChild<QLabel*>("replayBanner");
        QVERIFY(banner && banner->isVisible() && banner->text().contains("not the robot"));
        QVERIFY(window.findChildren<widgets::WalkControls*>().isEmpty());
    }

    // Without a window manager's button too: File ▸ Close replay and Ctrl+W close it.
    void closesFromItsMenuAndWithCtrlW() {
        auto* window = new app::ReplayWindow(path_, robot::paperRobot());
        window->setAttribute(Qt::WA_DeleteOnClose);
        QPointer<app::ReplayWindow> alive(window);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
        auto* close = window->findChild<QAction*>(QStringLiteral("actionCloseReplay"));
        QVERIFY(close);
        QCOMPARE(close->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_W));
        auto* file = window->findChild<QMenu*>(QStringLiteral("replayFileMenu"));
        QVERIFY(file && file->actions().contains(close));
        QApplication::setActiveWindow(window);
        QTRY_VERIFY(window->isActiveWindow());
        QTest::keyClick(window, Qt::Key_W, Qt::ControlModifier);
        QTRY_VERIFY(alive.isNull());
    }

    void playFeedsThePlotsAndTheEventLogToTheEnd() {
        app::ReplayWindow window(path_, robot::paperRobot());
        window.show();
        auto* speed = window.findChild<QComboBox*>("replaySpeed");
        QVERIFY(speed);
        speed->setCurrentIndex(speed->findData(100.0));
        QCOMPARE(window.player().speed(), 100.0);
        QTest::mouseClick(button(window, "replayPlay"), Qt::LeftButton);
        QVERIFY(window.player().playing());
        QCOMPARE(button(window, "replayPlay")->text(), QStringLiteral("Pause"));
        QTRY_VERIFY_WITH_TIMEOUT(!window.player().playing(), 30000); // played to the end
        QVERIFY(!window.history().empty());
        QCOMPARE(indexOf(window.history().at(window.history().size() - 1)), kSamples - 1);
        const QString log = window.eventLog()->toPlainText();
        QVERIFY2(log.contains("the robot fell"), qPrintable(log));
        // Stamped with its recorded time on the replay's clock (sample 950's robot time,
        // 3 + 9.5 s), not with the time it was shown at.
        QVERIFY2(log.contains("12.500 s  state      walking -> holding: the robot fell"),
                 qPrintable(log));
        for (int step = 1; step <= 4; ++step) // steps 1..4 end while playing; 5 runs to the end
            QVERIFY2(log.contains(QStringLiteral("step %1: XN_RMS").arg(step)), qPrintable(log));
    }

    void aClickOnTheTimelineSeeksAndThePeriodButtonsStep() {
        app::ReplayWindow window(path_, robot::paperRobot());
        window.resize(1000, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* timeline = window.findChild<widgets::ReplayTimeline*>("replayTimeline");
        QVERIFY(timeline);
        const int x = timeline->width() * 3 / 5;
        const double t = timeline->timeAt(x);
        QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(x, timeline->height() / 2));
        QCOMPARE(window.player().position_s(), t);
        // The replay runs on the robot's clock: sample i is stamped 3 + 0.01 i s.
        const int expected = static_cast<int>(std::floor((t - 3.0) / 0.01 + 1e-9));
        QCOMPARE(indexOf(*window.player().cursor().current()), expected);
        // The plots show what led up to it, ending there.
        QCOMPARE(indexOf(window.history().at(window.history().size() - 1)), expected);
        QVERIFY(window.history().size() > 100);
        // The event log holds what happened before t only: the fall comes at 12.5 s (robot
        // time); what the window says of its clock stays after the jump.
        QCOMPARE(window.eventLog()->toPlainText().contains("the robot fell"), t >= 12.5);
        QVERIFY(window.eventLog()->toPlainText().contains("robot's clock"));

        QTest::mouseClick(button(window, "replayStepForward"), Qt::LeftButton);
        QCOMPARE(indexOf(*window.player().cursor().current()), expected + 1);
        QCOMPARE(indexOf(window.history().at(window.history().size() - 1)), expected + 1);
        QTest::mouseClick(button(window, "replayStepBack"), Qt::LeftButton);
        QTest::mouseClick(button(window, "replayStepBack"), Qt::LeftButton);
        QCOMPARE(indexOf(*window.player().cursor().current()), expected - 1);
        QCOMPARE(indexOf(window.history().at(window.history().size() - 1)), expected - 1);
        QCOMPARE(window.findChild<QLabel*>("replayPosition")->text(),
                 QStringLiteral("%1 / 12.99 s").arg(3.0 + (expected - 1) * 0.01, 0, 'f', 2));
    }

    void recentSessionsRemembersWhatWasOpened() {
        QWidget live;
        app::RecentSessions recent(&live, robot::paperRobot());
        QVERIFY(recent.open(path_));
        QCOMPARE(recent.recent().value(0), QFileInfo(path_).absoluteFilePath());
        auto* replay = live.findChild<app::ReplayWindow*>();
        QVERIFY(replay && replay->isWindow() && replay->isVisible());
    }

    // A file that is no session is refused with a message that does not block the window (a
    // modal one would keep the live window's emergency stop button out of reach).
    void aFileThatIsNoSessionIsRefusedWithoutBlockingTheWindow() {
        QWidget live;
        app::RecentSessions recent(&live, robot::paperRobot());
        QTemporaryDir dir;
        const QString bogus = dir.filePath(QStringLiteral("not-a-session.db"));
        QFile f(bogus);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not an SQLite file\n");
        f.close();
        QVERIFY(!recent.open(bogus));
        auto* notice = live.findChild<QMessageBox*>(QStringLiteral("replayRefused"));
        QVERIFY(notice && notice->isVisible());
        QCOMPARE(QApplication::activeModalWidget(), nullptr);
        QVERIFY(live.findChild<app::ReplayWindow*>() == nullptr);
        notice->close();
    }

    void theCommandLineRefusesTheRobotsOptionsAndABadFile() {
        const auto console = [](const QStringList& args) {
            return test::runProgram(QStringLiteral(ZMP_CONSOLE_PATH), args);
        };
        auto r = console({"--replay", path_, "--walk", "3"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--walk") && r.err.contains("--replay"), qPrintable(r.err));
        r = console({"--replay", dir_.filePath("missing.db")});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("missing.db") && r.err.contains("no such file"), qPrintable(r.err));
        const QString text = dir_.filePath("notes.db");
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a session at all, just text that is long enough to be read as a header\n");
        f.close();
        r = console({"--replay", text});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("not a ZMP Console session"), qPrintable(r.err));
    }
};

QTEST_MAIN(TestReplayWindow)
#include "tst_ReplayWindow.moc"
