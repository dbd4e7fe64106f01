#include "loop/LoopStateMachine.h"

#include <QtTest>

using zmp::loop::LoopState;
using zmp::loop::LoopStateMachine;

class TestLoopStateMachine : public QObject {
    Q_OBJECT
private slots:
    void walkCycle() {
        LoopStateMachine m;
        QVERIFY(!m.stand()); // not connected yet
        QVERIFY(m.refusal().find("disconnected") != std::string::npos);
        auto t = m.linkUp();
        QVERIFY(t && t->from == LoopState::Disconnected && t->to == LoopState::Connected);
        QVERIFY(m.stand());
        QVERIFY(m.walk());
        QCOMPARE(m.state(), LoopState::Walking);
        QVERIFY(!m.walk());
        t = m.stop("4 steps done");
        QVERIFY(t && t->reason == "4 steps done");
        QCOMPARE(m.state(), LoopState::Stopping);
        QVERIFY(m.stepFinished());
        QCOMPARE(m.state(), LoopState::Standing);
    }

    void theRobotsOwnHoldAndTheConsoleLettingGoHoldAndMayBeResumed() {
        LoopStateMachine m;
        m.linkUp();
        m.stand();
        m.walk();
        auto t = m.robotHeld("the robot holds by itself");
        QVERIFY(t && t->from == LoopState::Walking && t->to == LoopState::Holding);
        QCOMPARE(m.holdReason(), std::string("the robot holds by itself"));
        QVERIFY(!m.walk());
        QVERIFY(m.resume()); // neither fallen nor lost: the operator may take it back
        QCOMPARE(m.state(), LoopState::Standing);
        t = m.consoleHold("interrupted: SIGTERM");
        QVERIFY(t && t->to == LoopState::Holding);
        QVERIFY(m.holdReason().find("interrupted: SIGTERM") != std::string::npos);
        LoopStateMachine idle;
        QVERIFY(!idle.robotHeld("no link")); // nothing to hold while disconnected
    }

    void emergencyStopHoldsFromAnyActiveState() {
        for (int start = 0; start < 4; ++start) {
            LoopStateMachine m;
            m.linkUp();
            if (start >= 1)
                m.stand();
            if (start >= 2)
                m.walk();
            if (start >= 3)
                m.stop("operator");
            const auto t = m.emergencyStop();
            QVERIFY(t);
            QCOMPARE(t->to, LoopState::Holding);
            QCOMPARE(m.holdReason(), std::string("emergency stop"));
            QVERIFY(!m.walk());
            QVERIFY(m.resume());
            QCOMPARE(m.state(), LoopState::Standing);
        }
    }

    void linkLossHoldsUntilTheLinkIsBack() {
        LoopStateMachine m;
        m.linkUp();
        m.stand();
        m.walk();
        auto t = m.linkLost("no sensor frame for 30 ms");
        QVERIFY(t && t->to == LoopState::Holding);
        QVERIFY(t->reason.find("no sensor frame") != std::string::npos);
        QVERIFY(!m.resume());
        QVERIFY(m.refusal().find("link is still lost") != std::string::npos);
        m.linkUp(); // frames again: the flag clears, the state stays holding
        QCOMPARE(m.state(), LoopState::Holding);
        QVERIFY(m.resume());
    }

    void aFallCannotBeResumed() {
        LoopStateMachine m;
        m.linkUp();
        m.stand();
        m.walk();
        QVERIFY(m.fell());
        QVERIFY(!m.resume());
        QVERIFY(m.linkClosed("operator disconnected"));
        QCOMPARE(m.state(), LoopState::Disconnected);
        QVERIFY(m.linkUp());
        QVERIFY(m.stand());
    }
};

QTEST_APPLESS_MAIN(TestLoopStateMachine)
#include "tst_LoopStateMachine.moc"
