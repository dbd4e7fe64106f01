// The Walk panel's words, offscreen: a walk's outcome in the operator's words, not its machine
// name ("emergency stop", not "emergency_stop"; the machine name stays the `outcome` property
// scripts and tests read), a count of steps that agrees with its number ("1 step"), and a hold
// caused by a loss of the link that says so once the link is up again instead of the loss as if
// it were now (a robot killed and started again, a transient loss).
#include "widgets/WalkControls.h"
#include "widgets/WalkSummary.h"

#include "loop/WalkResult.h"

#include <QLabel>
#include <QtTest>

using namespace zmp;
using zmp::loop::WalkOutcome;
using Phase = zmp::link::ConnectionState::Phase;

namespace {

link::ConnectionState phase(Phase p) {
    link::ConnectionState s;
    s.phase = p;
    return s;
}

} // namespace

class TestWalkPanel : public QObject {
    Q_OBJECT
private slots:
    void theOutcomeIsSaidInWords_data() {
        QTest::addColumn<WalkOutcome>("outcome");
        QTest::addColumn<QString>("machine");
        QTest::addColumn<QString>("words");
        QTest::newRow("emergency stop") << WalkOutcome::EmergencyStop << "emergency_stop"
                                        << "emergency stop";
        QTest::newRow("robot held") << WalkOutcome::RobotHeld << "robot_held"
                                    << "the robot held by itself";
        QTest::newRow("link lost") << WalkOutcome::LinkLost << "link_lost"
                                   << "link lost";
        QTest::newRow("walked") << WalkOutcome::Walked << "walked"
                                << "walked";
    }
    void theOutcomeIsSaidInWords() {
        QFETCH(WalkOutcome, outcome);
        QFETCH(QString, machine);
        QFETCH(QString, words);
        widgets::WalkSummary summary;
        summary.showStarted(4);
        loop::WalkResult result(4);
        result.addStep(0, 0.2, 1.0, 200);
        result.setEnded({outcome, "why"});
        summary.showResult(result);
        QCOMPARE(summary.outcome(), machine); // for scripts and tests, unchanged
        QVERIFY2(summary.text().startsWith(QStringLiteral("Walk: %1, 1 of 4 steps").arg(words)),
                 qPrintable(summary.text()));
        const QString said = summary.text().section(QLatin1Char(';'), 0, 0); // before XN_RMS
        QVERIFY2(!said.contains(QLatin1Char('_')), qPrintable(said));
    }

    void oneStepIsOneStep() {
        widgets::WalkSummary summary;
        summary.showStarted(0); // until stopped
        summary.showStepEnded();
        QCOMPARE(summary.text(), QStringLiteral("Walk in progress: 1 step (until stopped)"));
        summary.showStepEnded();
        QCOMPARE(summary.text(), QStringLiteral("Walk in progress: 2 steps (until stopped)"));
        summary.showStarted(1);
        QCOMPARE(summary.text(), QStringLiteral("Walk in progress: 0 of 1 step"));
    }

    // The robot restarted (or its frames came back): the hold stays, its cause is past.
    void aHoldAfterALossSaysTheLinkIsUpAgain() {
        widgets::WalkControls controls;
        auto* reason = controls.findChild<QLabel*>(QStringLiteral("reasonLabel"));
        QVERIFY(reason);
        const QString lost = QStringLiteral("link lost: /dev/pts/3 lost: Resource unavailable");
        controls.showConnection(phase(Phase::Connected));
        controls.setState(session::LoopState::Walking, QStringLiteral("walk"));
        controls.setState(session::LoopState::Holding, lost);
        controls.showConnection(phase(Phase::Reconnecting));
        QCOMPARE(controls.reasonShown(), lost); // down: the loss is the present
        controls.showConnection(phase(Phase::Connected));
        QVERIFY2(controls.reasonShown().startsWith(QStringLiteral("The link is up again")),
                 qPrintable(controls.reasonShown()));
        QVERIFY(controls.reasonShown().contains(lost)); // why it holds, still said
        QCOMPARE(reason->toolTip(), controls.reasonShown());
        // Resumed: a new state, its own reason.
        controls.setState(session::LoopState::Standing, QStringLiteral("resumed"));
        QCOMPARE(controls.reasonShown(), QStringLiteral("resumed"));
    }

    // A hold with the link up all along (Esc) keeps its reason as it is.
    void aHoldWithTheLinkUpKeepsItsReason() {
        widgets::WalkControls controls;
        controls.showConnection(phase(Phase::Connected));
        controls.setState(session::LoopState::Holding, QStringLiteral("emergency stop"));
        controls.showConnection(phase(Phase::Connected));
        QCOMPARE(controls.reasonShown(), QStringLiteral("emergency stop"));
    }
};

QTEST_MAIN(TestWalkPanel)
#include "tst_WalkPanel.moc"
