// The CoM-state PD (issue 15) on inputs whose corrections are worked out by hand: the law
// c = K_c·x + K_v·v, v the rate of x filtered to 0.8 of the last rate per period; the ZMP error
// takes no part; reset forgets the rate; gains that are not numbers are refused by name.
#include "control/ComStateController.h"
#include "control/Errors.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace zmp::control;

namespace {

// The time constant at which exp(-dt/T) = 0.8 for dt = 10 ms: the rate filter keeps 0.8 of the
// last rate each period, so the expected values below are exact decimals.
const double kTau = 0.01 / std::log(1.25);

ControlInput com(double error_m, double change_m, double zmpError_m = 0, double zmpChange_m = 0) {
    ControlInput in;
    in.error_m = zmpError_m;
    in.errorChange_m = zmpChange_m;
    in.period_s = 0.01;
    in.comError_m = error_m;
    in.comErrorChange_m = change_m;
    return in;
}

} // namespace

class TestComStateController : public QObject {
    Q_OBJECT
private slots:
    void kindIsCom() { QCOMPARE(ComStateController({3, 1, kTau}).kind(), std::string_view("com")); }

    // K_c 3 rad/m, K_v 1 rad·s/m. x: 10 mm (from 0), 12 mm, 12 mm, 9 mm.
    //   v1 = 0.2 · 10 mm / 10 ms            = 0.2 m/s     c1 = 0.030 + 0.2   = 0.230 rad
    //   v2 = 0.8 · 0.2 + 0.2 · 0.2          = 0.2 m/s     c2 = 0.036 + 0.2   = 0.236 rad
    //   v3 = 0.8 · 0.2                      = 0.16 m/s    c3 = 0.036 + 0.16  = 0.196 rad
    //   v4 = 0.8 · 0.16 + 0.2 · (−0.3)      = 0.068 m/s   c4 = 0.027 + 0.068 = 0.095 rad
    void followsTheLawOnHandComputedInputs() {
        ComStateController c({3, 1, kTau});
        const double tolerance = 1e-12;
        QVERIFY(std::abs(c.correction(com(0.010, 0.010)) - 0.230) < tolerance);
        QVERIFY(std::abs(c.filteredRate() - 0.2) < tolerance);
        QVERIFY(std::abs(c.correction(com(0.012, 0.002)) - 0.236) < tolerance);
        QVERIFY(std::abs(c.correction(com(0.012, 0.0)) - 0.196) < tolerance);
        QVERIFY(std::abs(c.correction(com(0.009, -0.003)) - 0.095) < tolerance);
        QVERIFY(std::abs(c.filteredRate() - 0.068) < tolerance);
    }

    // A CoM behind the reference's (negative error) leans the robot forward (negative c).
    void theSignFollowsTheCoMError() {
        ComStateController c({3, 0, 0});
        QVERIFY(std::abs(c.correction(com(-0.02, 0.0)) + 0.06) < 1e-15);
        QVERIFY(std::abs(c.correction(com(0.02, 0.0)) - 0.06) < 1e-15);
    }

    // Without the filter: c = K_c·x + K_v·Δx/dt.
    void unfilteredIsProportionalPlusDifference() {
        ComStateController c({4, 0.5, 0});
        QVERIFY(std::abs(c.correction(com(0.005, 0.001)) - (0.020 + 0.05)) < 1e-15);
    }

    // The ZMP error and its change take no part: the same CoM input, any ZMP input, the same c.
    void theZmpErrorIsNotUsed() {
        ComStateController a({3, 1, kTau});
        ComStateController b({3, 1, kTau});
        for (int k = 0; k < 20; ++k) {
            const double x = 0.001 * k;
            QCOMPARE(a.correction(com(x, 0.001)), b.correction(com(x, 0.001, 0.05 * k, -0.3)));
        }
    }

    void resetForgetsTheRate() {
        ComStateController c({3, 1, kTau});
        c.correction(com(0.01, 0.01));
        QVERIFY(c.filteredRate() != 0);
        c.reset();
        QCOMPARE(c.filteredRate(), 0.0);
        // After the reset only the proportional part and this period's rate: as new.
        QVERIFY(std::abs(c.correction(com(0.01, 0.0)) - 0.03) < 1e-15);
    }

    void refusesGainsThatAreNotNumbers_data() {
        QTest::addColumn<double>("kc");
        QTest::addColumn<double>("kv");
        QTest::addColumn<double>("tau");
        QTest::addColumn<QString>("message");
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QTest::newRow("kc NaN") << nan << 1.0 << 0.045 << "com: kc must be a finite number";
        QTest::newRow("kv infinite") << 3.0 << inf << 0.045 << "com: kv must be a finite number";
        QTest::newRow("negative T")
            << 3.0 << 1.0 << -0.01
            << "com: the derivative filter's time constant must be >= 0 s, got -0.01";
    }

    void refusesGainsThatAreNotNumbers() {
        QFETCH(double, kc);
        QFETCH(double, kv);
        QFETCH(double, tau);
        QFETCH(QString, message);
        try {
            ComStateController c({kc, kv, tau});
            QFAIL("accepted");
        } catch (const InputError& e) {
            QCOMPARE(QString::fromUtf8(e.what()), message);
        }
    }
};

QTEST_APPLESS_MAIN(TestComStateController)
#include "tst_ComStateController.moc"
