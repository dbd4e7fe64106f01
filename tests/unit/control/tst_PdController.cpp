// The PD teacher against its analytic responses.
#include "control/Errors.h"
#include "control/PdController.h"

#include <QtTest>

#include <cmath>

using namespace zmp::control;

class TestPdController : public QObject {
    Q_OBJECT
private slots:
    // Without filtering: c = kp e + kd Δe/dt, exactly.
    void unfilteredIsProportionalPlusDifference() {
        PdController pd({2.0, 0.5, 0.0});
        QCOMPARE(pd.correction({0.01, 0.002, 0.01}), 2.0 * 0.01 + 0.5 * 0.002 / 0.01);
        QCOMPARE(pd.correction({-0.02, -0.03, 0.02}), 2.0 * -0.02 + 0.5 * -0.03 / 0.02);
        QCOMPARE(pd.correction({0.0, 0.0, 0.01}), 0.0);
    }

    // The error steps to E during the first period (rising linearly within it) and then holds.
    // The continuous PD with filtered derivative, C(s) = kp + kd s / (T s + 1), answers this
    // input with u(t) = kp E + kd (E/dt) (1 - exp(-dt/T)) exp(-(t - dt)/T) for t >= dt; the
    // controller must give that at every sample instant t = (k + 1) dt.
    void stepResponseIsTheContinuousOneAtEverySample_data() {
        QTest::addColumn<double>("dt");
        QTest::addColumn<double>("tau");
        QTest::newRow("100 Hz, T 50 ms") << 0.01 << 0.05;
        QTest::newRow("200 Hz, T 20 ms") << 0.005 << 0.02;
        QTest::newRow("50 Hz, T 5 ms") << 0.02 << 0.005;
    }

    void stepResponseIsTheContinuousOneAtEverySample() {
        QFETCH(double, dt);
        QFETCH(double, tau);
        const double kp = -3.0, kd = -0.4, step = 0.012;
        PdController pd({kp, kd, tau});
        for (int k = 0; k < 200; ++k) {
            const double t = (k + 1) * dt;
            const double expected = kp * step + kd * (step / dt) * (1.0 - std::exp(-dt / tau)) *
                                                    std::exp(-(t - dt) / tau);
            const double actual = pd.correction({step, k == 0 ? step : 0.0, dt});
            QVERIFY2(std::abs(actual - expected) <= 1e-12 * std::abs(kd * step / dt),
                     qPrintable(QStringLiteral("k %1: %2 vs %3").arg(k).arg(actual).arg(expected)));
        }
    }

    // As the period shrinks, the response tends to the ideal step response
    // u(t) = kp E + kd (E / T) exp(-t / T); the gap is of order dt / T.
    void tendsToTheIdealStepResponse() {
        const double kp = 1.5, kd = 0.2, tau = 0.04, step = 0.01;
        double previousGap = std::numeric_limits<double>::infinity();
        for (const double dt : {0.004, 0.001, 0.00025}) {
            PdController pd({kp, kd, tau});
            double gap = 0.0;
            const int samples = static_cast<int>(0.2 / dt);
            for (int k = 0; k < samples; ++k) {
                const double t = (k + 1) * dt;
                const double ideal = kp * step + kd * (step / tau) * std::exp(-t / tau);
                gap =
                    std::max(gap, std::abs(pd.correction({step, k == 0 ? step : 0.0, dt}) - ideal));
            }
            const double peak = kd * step / tau;
            QVERIFY2(gap <= peak * dt / tau,
                     qPrintable(QStringLiteral("dt %1: gap %2").arg(dt).arg(gap)));
            QVERIFY(gap < previousGap / 3.0);
            previousGap = gap;
        }
    }

    void outputIsLimited() {
        PdController pd({10.0, 0.0, 0.0, 0.2});
        QCOMPARE(pd.correction({0.1, 0.0, 0.01}), 0.2);
        QCOMPARE(pd.correction({-0.1, 0.0, 0.01}), -0.2);
        QCOMPARE(pd.correction({0.01, 0.0, 0.01}), 0.1);
    }

    void resetForgetsTheDerivative() {
        PdController pd({0.0, 1.0, 0.1});
        pd.correction({0.01, 0.01, 0.01});
        QVERIFY(pd.filteredDerivative() != 0.0);
        pd.reset();
        QCOMPARE(pd.filteredDerivative(), 0.0);
        QCOMPARE(pd.correction({0.01, 0.0, 0.01}), 0.0);
    }

    // A period that is not positive carries no rate: the filtered derivative is held.
    void badPeriodsHoldTheDerivative() {
        PdController pd({0.0, 1.0, 0.0});
        const double first = pd.correction({0.0, 0.01, 0.01});
        QCOMPARE(first, 1.0);
        QCOMPARE(pd.correction({0.0, 0.5, 0.0}), first);
        QCOMPARE(pd.correction({0.0, 0.5, -1.0}), first);
        QCOMPARE(pd.correction({0.0, 0.5, std::nan("")}), first);
    }

    void rejectsBadGains() {
        QVERIFY_THROWS_EXCEPTION(InputError, PdController({std::nan(""), 0.0, 0.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, PdController({1.0, INFINITY, 0.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, PdController({1.0, 0.0, -0.1}));
        QVERIFY_THROWS_EXCEPTION(InputError, PdController({1.0, 0.0, 0.0, 0.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, PdController({1.0, 0.0, 0.0, -1.0}));
    }
};

QTEST_APPLESS_MAIN(TestPdController)
#include "tst_PdController.moc"
