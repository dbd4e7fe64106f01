// The console's Walk, Stop, emergency stop and Disconnect buttons on the real built-in
// simulator (lock-step), offscreen: the Walk button's walk is the session's loop::WalkRun
// (issue 12), and the window shows its typed outcome and result from WalkRun::finished.
#include "ConsoleSession.h"
#include "MainWindow.h"

#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "tst_StandingConsole.h"
#include "widgets/WalkSummary.h"

#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QtTest>

using namespace zmp;
using test::button;
using test::stateText;

namespace {

using test::kStepTimeout_ms;

struct StandingConsole : test::StandingConsole {
    widgets::WalkSummary* summary() {
        return window.findChild<widgets::WalkSummary*>(QStringLiteral("walkSummary"));
    }
};

double mean(const QSignalSpy& spy, int argument) {
    double sum = 0;
    for (const auto& call : spy) {
        sum += call.at(argument).toDouble();
    }
    return sum / static_cast<double>(spy.count());
}

} // namespace

class TestWalkButtons : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // Walk N: N steps walked, the window says `walked` with the steps and the mean indexes of
    // the steps the loop reported (the oracle: BalanceLoop::stepFinished, not the run).
    void walkButtonWalksTheStepsAndShowsTheResult() {
        StandingConsole c;
        QVERIFY(c.stand());
        QSignalSpy steps(c.session.loop(), &loop::BalanceLoop::stepFinished);
        QSignalSpy finished(&c.session, &app::ConsoleSession::walkFinished);
        QVERIFY(c.session.walkInProgress() == nullptr);

        c.walk(2);
        QVERIFY(c.session.walkInProgress() != nullptr); // the session's WalkRun
        QCOMPARE(c.summary()->outcome(), QStringLiteral("walking"));
        QVERIFY(c.summary()->text().contains(QStringLiteral("in progress")));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 2 * kStepTimeout_ms);

        QCOMPARE(c.summary()->outcome(), QStringLiteral("walked"));
        QCOMPARE(steps.count(), 2);
        const QString text = c.summary()->text();
        QVERIFY2(text.contains(QStringLiteral("2 of 2 steps")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("XN_RMS %1").arg(mean(steps, 1), 0, 'f', 3)),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("NM_RMS %1").arg(mean(steps, 2), 0, 'f', 2)),
                 qPrintable(text));
        QVERIFY(c.session.walkInProgress() == nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(c.window), QStringLiteral("Standing"), 5000);
        QVERIFY(button(c.window, "walkButton")->isEnabled()); // another walk may begin
    }

    void stopMidWalkEndsItStopped() {
        StandingConsole c;
        QVERIFY(c.stand());
        QSignalSpy steps(c.session.loop(), &loop::BalanceLoop::stepFinished);
        c.walk(1000);
        QTRY_VERIFY_WITH_TIMEOUT(steps.count() >= 1, kStepTimeout_ms); // mid-walk
        QTRY_VERIFY(c.summary()->text().contains(QStringLiteral("1 of 1000 steps")));

        QTest::mouseClick(button(c.window, "stopButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(c.summary()->outcome(), QStringLiteral("stopped"),
                                  kStepTimeout_ms);
        QVERIFY(c.session.walkInProgress() == nullptr);
        QVERIFY(c.summary()->text().contains(QStringLiteral("of 1000 steps")));
        QTRY_COMPARE_WITH_TIMEOUT(stateText(c.window), QStringLiteral("Standing"), 5000);
    }

    void emergencyStopMidWalkEndsItAndHolds() {
        StandingConsole c;
        QVERIFY(c.walkingLong());
        QTest::mouseClick(button(c.window, "emergencyButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(c.summary()->outcome(), QStringLiteral("emergency_stop"), 5000);
        QCOMPARE(c.loopState(), session::LoopState::Holding);
        QTRY_COMPARE(stateText(c.window), QStringLiteral("Holding"));
        QVERIFY(!button(c.window, "walkButton")->isEnabled());
    }

    void disconnectMidWalkEndsItStopped() {
        StandingConsole c;
        QVERIFY(c.walkingLong());
        QTest::mouseClick(button(c.window, "disconnectButton"), Qt::LeftButton);
        // Asked first (LetGoGuard), then held and closed.
        QPushButton* confirm = nullptr;
        QTRY_VERIFY((confirm = c.window.findChild<QPushButton*>(QStringLiteral("letGoConfirm"))));
        QTest::mouseClick(confirm, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(c.summary()->outcome(), QStringLiteral("stopped"), 5000);
        QVERIFY(c.summary()->text().contains(QStringLiteral("disconnected")));
        QCOMPARE(c.loopState(), session::LoopState::Disconnected);
    }

    // One walk at a time: a second one asked while the first is in progress is refused, and
    // the first goes on.
    void aSecondWalkIsRefusedWhileOneIsInProgress() {
        StandingConsole c;
        QVERIFY(c.stand());
        QSignalSpy refused(&c.session, &app::ConsoleSession::walkRefused);
        c.walk(1000);
        auto* first = c.session.walkInProgress();
        QVERIFY(first != nullptr);
        QVERIFY(c.session.startWalk({}) == nullptr);
        QCOMPARE(refused.count(), 1);
        QCOMPARE(c.session.walkInProgress(), first);
        QCOMPARE(c.summary()->outcome(), QStringLiteral("walking"));
        QTest::mouseClick(button(c.window, "emergencyButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(c.summary()->outcome(), QStringLiteral("emergency_stop"), 5000);
    }
};

QTEST_MAIN(TestWalkButtons)
#include "tst_WalkButtons.moc"
