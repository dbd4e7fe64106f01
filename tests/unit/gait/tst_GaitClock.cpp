// Gait timing (core/gait/GaitClock): step k's double support centred on t = k*T0, footprint k
// supporting step k, and the references' shape agreeing with the phases it reports.
#include "gait/GaitClock.h"
#include "gait/Reference.h"

#include <QtTest>

#include <cmath>

using namespace zmp::gait;

class TestGaitClock : public QObject {
    Q_OBJECT
private slots:
    void phasesOfTheFirstStep() {
        const GaitClock clock(1.0, 20.0); // T_ds = 2*T0/DSP = 0.1 s
        QCOMPARE(clock.doubleSupportTime(), 0.1);
        QCOMPARE(clock.singleSupportTime(), 0.9);

        GaitInstant g = clock.at(-0.05); // step 0 begins: double support from footprint -1
        QCOMPARE(g.step, 0LL);
        QVERIFY(g.phase == Phase::Double);
        QVERIFY(std::fabs(g.timeInStep) < 1e-15);

        g = clock.at(0.0); // the double support's centre
        QVERIFY(g.phase == Phase::Double);
        QVERIFY(std::fabs(g.timeInPhase - 0.05) < 1e-15);
        QVERIFY(std::fabs(g.phaseDuration - 0.1) < 1e-15);

        g = clock.at(0.5); // mid single support on footprint 0
        QCOMPARE(g.step, 0LL);
        QVERIFY(g.phase == Phase::Single);
        QCOMPARE(g.supportFoot, 0LL);
        QVERIFY(g.supportSide == Side::Left);
        QVERIFY(std::fabs(g.timeInPhase - 0.45) < 1e-15);
        QVERIFY(std::fabs(g.phaseDuration - 0.9) < 1e-15);

        g = clock.at(0.96); // step 1's double support has begun
        QCOMPARE(g.step, 1LL);
        QVERIFY(g.phase == Phase::Double);
        QVERIFY(g.supportSide == Side::Right);
    }

    void negativeTimesAndOtherFirstFoot() {
        const GaitClock clock(2.0, 10.0, Side::Right); // T_ds = 0.4 s
        const GaitInstant g = clock.at(-1.0);          // step -1: [-2.2, -0.2)
        QCOMPARE(g.step, -1LL);
        QVERIFY(g.phase == Phase::Single);
        QCOMPARE(g.supportFoot, -1LL);
        QVERIFY(g.supportSide == Side::Left);
        QVERIFY(std::fabs(g.timeInStep - 1.2) < 1e-12);
        QVERIFY(clock.side(0) == Side::Right);
        QVERIFY(clock.side(-2) == Side::Right);
        QVERIFY(clock.side(3) == Side::Left);
    }

    void instantsAddUp() {
        // t = start of step k + time in step, in [0, T0); phases tile the step.
        const GaitClock clock(0.7, 7.0);
        for (int i = -3000; i <= 3000; ++i) {
            const double t = i * 0.00137;
            const GaitInstant g = clock.at(t);
            QVERIFY(g.timeInStep >= 0.0 && g.timeInStep < 0.7);
            QVERIFY(std::fabs(clock.stepStart(g.step) + g.timeInStep - t) < 1e-12);
            const double phaseStart = g.phase == Phase::Double ? 0.0 : clock.doubleSupportTime();
            QVERIFY(std::fabs(phaseStart + g.timeInPhase - g.timeInStep) < 1e-12);
            QVERIFY(g.timeInPhase <= g.phaseDuration);
        }
    }

    void phasesMatchTheReference() {
        // Kurt's ZMP: under footprint k (|x - k*B| <= b) in single support; in double support it
        // passes from the front of footprint k-1 to the back of footprint k, and is linear in
        // each phase (equal second differences vanish).
        ReferenceParameters p;
        p.kind = ReferenceKind::Kurt;
        const Reference r(p);
        for (int i = -500; i <= 1500; ++i) {
            const double t = i * 0.002 + 0.0003;
            const Reference::Point pt = r.at(t);
            const double k = static_cast<double>(pt.gait.step);
            if (pt.gait.phase == Phase::Single) {
                QVERIFY(std::fabs(pt.world.zmp - k * p.stepLength) <= p.halfFoot);
            } else {
                QVERIFY(pt.world.zmp <= (k - 1) * p.stepLength + p.halfFoot);
                QVERIFY(pt.world.zmp >= k * p.stepLength - p.halfFoot);
            }
            const double h = 1e-4;
            if (pt.gait.timeInPhase > h && pt.gait.timeInPhase < pt.gait.phaseDuration - h) {
                const double second =
                    r.at(t + h).world.zmp - 2 * pt.world.zmp + r.at(t - h).world.zmp;
                QVERIFY(std::fabs(second) < 1e-15);
            }
        }
    }

    void badTimingIsRefused() {
        try {
            GaitClock clock(0.0, 20.0);
            QFAIL("T0 = 0 was accepted");
        } catch (const ParameterError& e) {
            QCOMPARE(e.problems().front().parameter, std::string("step-time"));
            QVERIFY(std::string(e.what()).find("step time T0") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(ParameterError, GaitClock(1.0, 1.5)); // window > T0
        const GaitClock clock(1.0, 20.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, clock.at(INFINITY));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, clock.at(1e300));
    }

    void namesOfPhasesAndSides() {
        QCOMPARE(toString(Phase::Single), std::string_view("single"));
        QCOMPARE(toString(Phase::Double), std::string_view("double"));
        QCOMPARE(toString(Side::Left), std::string_view("left"));
        QCOMPARE(toString(Side::Right), std::string_view("right"));
    }
};

QTEST_APPLESS_MAIN(TestGaitClock)
#include "tst_GaitClock.moc"
