// loop::WalkOutcome (issue 12): each outcome's machine name (the JSON summary's `ended`) and
// exit status, against the table of docs/cli.md written out here; all names and the codes of
// the outcomes that had none before are distinct.
#include "loop/WalkOutcome.h"

#include <QtTest>

#include <set>
#include <string>

using zmp::loop::WalkOutcome;

class TestWalkOutcome : public QObject {
    Q_OBJECT
private slots:
    void namesAndCodesAreTheDocumentedOnes_data() {
        QTest::addColumn<WalkOutcome>("outcome");
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("code");
        QTest::newRow("walked") << WalkOutcome::Walked << "walked" << 0;
        QTest::newRow("fell") << WalkOutcome::Fell << "fell" << 3;
        QTest::newRow("link lost") << WalkOutcome::LinkLost << "link_lost" << 4;
        QTest::newRow("timed out") << WalkOutcome::TimedOut << "timed_out" << 4;
        QTest::newRow("no robot") << WalkOutcome::NoRobot << "no_robot" << 4;
        QTest::newRow("refused") << WalkOutcome::Refused << "refused" << 9;
        QTest::newRow("robot held") << WalkOutcome::RobotHeld << "robot_held" << 6;
        QTest::newRow("stopped") << WalkOutcome::Stopped << "stopped" << 7;
        QTest::newRow("emergency stop") << WalkOutcome::EmergencyStop << "emergency_stop" << 8;
        QTest::newRow("interrupted") << WalkOutcome::Interrupted << "interrupted" << 130;
    }
    void namesAndCodesAreTheDocumentedOnes() {
        QFETCH(WalkOutcome, outcome);
        QFETCH(QString, name);
        QFETCH(int, code);
        QCOMPARE(QString::fromLatin1(zmp::loop::machineName(outcome)), name);
        QCOMPARE(zmp::loop::exitCode(outcome), code);
    }

    void theNewOutcomesHaveCodesOfTheirOwn() {
        std::set<int> codes{0, 1, 2, 3, 4, 5}; // walked, internal, usage, fell, link, file
        for (auto o : {WalkOutcome::RobotHeld, WalkOutcome::Stopped, WalkOutcome::EmergencyStop,
                       WalkOutcome::Interrupted}) {
            QVERIFY2(codes.insert(zmp::loop::exitCode(o)).second, zmp::loop::machineName(o));
        }
    }
};

QTEST_APPLESS_MAIN(TestWalkOutcome)
#include "tst_WalkOutcome.moc"
