// loop::WalkOutcome (issue 12): each outcome's machine name (the JSON summary's `ended`) and
// exit status, against the table of docs/cli.md written out here; all names and the codes of
// the outcomes that had none before are distinct.
#include "loop/WalkOutcome.h"
#include "loop/WalkResult.h"

#include <QJsonArray>
#include <QJsonObject>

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

    // The operator's words (the console's Walk panel): one for each outcome, none the same,
    // none a machine name with its underscore.
    void everyOutcomeHasWordsOfItsOwn() {
        std::set<std::string> words;
        for (auto o :
             {WalkOutcome::Walked, WalkOutcome::Fell, WalkOutcome::LinkLost, WalkOutcome::RobotHeld,
              WalkOutcome::Stopped, WalkOutcome::EmergencyStop, WalkOutcome::TimedOut,
              WalkOutcome::Interrupted, WalkOutcome::NoRobot, WalkOutcome::Refused}) {
            const std::string w = zmp::loop::operatorWords(o);
            QVERIFY2(!w.empty() && w.find('_') == std::string::npos, w.c_str());
            QVERIFY2(words.insert(w).second, w.c_str());
        }
        QCOMPARE(zmp::loop::stepCount(1), std::string("1 step"));
        QCOMPARE(zmp::loop::stepCount(0), std::string("0 steps"));
        QCOMPARE(zmp::loop::stepCount(4), std::string("4 steps"));
    }

    // The fault: an emergency stop in step 4 of 4 read "4 of 4 steps" (the step in progress is
    // measured at the walk's end, eqs. 12-13, and was counted as walked).
    void aStepCutShortIsMeasuredButNotCountedAsWalked() {
        zmp::loop::WalkResult r(4);
        r.addStep(0, 0.2, 1.0, 200);
        r.addStep(1, 0.4, 2.0, 200);
        r.addStep(2, 0.6, 3.0, 200);
        r.markNextStepCutShort();
        r.addStep(3, 0.8, 4.0, 20);
        r.setEnded({WalkOutcome::EmergencyStop, "emergency stop by the operator"});
        QCOMPARE(r.stepsDone(), 3);
        QCOMPARE(r.stepCutShort(), 3);
        const QJsonObject json = r.toJson();
        QCOMPARE(json["steps_done"].toInt(), 3);
        QCOMPARE(json["step_cut_short"].toInt(), 3);
        QCOMPARE(json["per_step"].toArray().size(), 4);
        QCOMPARE(json["per_step"].toArray().at(2).toObject()["complete"].toBool(), true);
        QCOMPARE(json["per_step"].toArray().at(3).toObject()["complete"].toBool(), false);
        QCOMPARE(json["xn_rms"].toDouble(), (0.2 + 0.4 + 0.6 + 0.8) / 4); // every step measured
        QVERIFY(r.toText().contains(QStringLiteral("step 3 was cut short")));

        zmp::loop::WalkResult whole(2); // every step to its end: nothing cut short
        whole.addStep(0, 0.1, 1.0, 200);
        whole.addStep(1, 0.1, 1.0, 200);
        QCOMPARE(whole.stepsDone(), 2);
        QVERIFY(whole.toJson()["step_cut_short"].isNull());
    }
};

QTEST_APPLESS_MAIN(TestWalkOutcome)
#include "tst_WalkOutcome.moc"
