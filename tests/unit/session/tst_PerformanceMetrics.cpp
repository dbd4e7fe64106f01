// Eqs. 12-13 (XN_RMS, NM_RMS) against analytic values: constant errors, sinusoids whose RMS is
// A/sqrt(2), walks of known steps, and which samples count as the walk's.
#include "session/PerformanceIndexes.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace zmp::session;

namespace {

constexpr double kXs = kPaperSensorX_m;
constexpr double kPi = std::numbers::pi;

LoopSample walking(int step, double xZmp, double xZmpRef, double theta_rad,
                   LoopState state = LoopState::Walking) {
    LoopSample s;
    s.state = state;
    s.step = step;
    s.xZmp_m = xZmp;
    s.xZmpRef_m = xZmpRef;
    s.thetaTorso_rad = theta_rad;
    s.error_m = 1e6; // not what eq. 12 reads: X_ZMP - X_ZMP_ref is
    return s;
}

bool close(double a, double b, double tolerance = 1e-12) {
    return std::abs(a - b) <= tolerance * std::max(1.0, std::abs(b));
}

} // namespace

class TestPerformanceMetrics : public QObject {
    Q_OBJECT
private slots:
    void constantErrorGivesItsMagnitude() {
        // e = -0.2 X_S on every sample: RMS |e| / X_S = 0.2; theta = 3 degrees throughout.
        std::vector<LoopSample> samples;
        for (int j = 0; j < 57; ++j) {
            samples.push_back(walking(1, 0.01 - 0.2 * kXs, 0.01, 3.0 * kPi / 180.0));
        }
        const WalkIndexes w = performanceIndexes(samples);
        QCOMPARE(w.steps.size(), std::size_t{1});
        QCOMPARE(w.steps[0].samples, std::size_t{57});
        QVERIFY2(close(w.xnRms, 0.2), qPrintable(QString::number(w.xnRms, 'g', 17)));
        QVERIFY2(close(w.nmRms_deg, 3.0), qPrintable(QString::number(w.nmRms_deg, 'g', 17)));
    }

    void sinusoidRmsIsAmplitudeOverRootTwo() {
        // N equally spaced samples over whole periods: the mean of sin^2 is exactly 1/2.
        const double a = 0.013;
        const double b_deg = 7.5;
        std::vector<LoopSample> samples;
        const int n = 200;
        for (int j = 0; j < n; ++j) {
            const double phase = 2 * kPi * 3 * j / n; // three periods
            samples.push_back(
                walking(2, 0.02 + a * std::sin(phase), 0.02, b_deg * kPi / 180 * std::cos(phase)));
        }
        const WalkIndexes w = performanceIndexes(samples);
        QVERIFY(close(w.xnRms, a / std::sqrt(2.0) / kXs, 1e-9));
        QVERIFY(close(w.nmRms_deg, b_deg / std::sqrt(2.0), 1e-9));
    }

    void walkIsTheMeanOverKnownSteps() {
        // Four steps of constant errors e_i and torso angles t_i, of different lengths:
        // XN_RMS = mean(|e_i|) / X_S and NM_RMS = mean(|t_i|), whatever the lengths.
        const double e[] = {0.004, -0.01, 0.0, 0.02};
        const double t_deg[] = {1.0, -2.0, 4.0, 0.5};
        const int n[] = {10, 35, 1, 200};
        std::vector<LoopSample> samples;
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < n[i]; ++j) {
                samples.push_back(walking(i + 1, 0.03 + e[i], 0.03, t_deg[i] * kPi / 180));
            }
        }
        const WalkIndexes w = performanceIndexes(samples);
        QCOMPARE(w.steps.size(), std::size_t{4});
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(w.steps[i].step, i + 1);
            QCOMPARE(w.steps[i].samples, static_cast<std::size_t>(n[i]));
            QVERIFY(close(w.steps[i].xnRms, std::abs(e[i]) / kXs, 1e-9));
            QVERIFY(close(w.steps[i].nmRms_deg, std::abs(t_deg[i]), 1e-12));
        }
        QVERIFY(close(w.xnRms, (0.004 + 0.01 + 0.0 + 0.02) / 4 / kXs, 1e-9));
        QVERIFY(close(w.nmRms_deg, (1.0 + 2.0 + 4.0 + 0.5) / 4, 1e-12));
    }

    void streamingFinishesAStepWhenTheStepChanges() {
        PerformanceAccumulator acc(0.05);
        QVERIFY(!acc.add(1, 0.01, 0.0));
        QVERIFY(!acc.add(1, -0.01, 0.0));
        const auto first = acc.add(2, 0.03, 0.0); // the step number changed: step 1 is done
        QVERIFY(first.has_value());
        QCOMPARE(first->step, 1);
        QCOMPARE(first->samples, std::size_t{2});
        QVERIFY(close(first->xnRms, 0.01 / 0.05));
        QCOMPARE(acc.walk().steps.size(), std::size_t{1}); // step 2 is still in progress
        const auto second = acc.finish();
        QVERIFY(second.has_value());
        QCOMPARE(second->step, 2);
        QVERIFY(close(second->xnRms, 0.03 / 0.05));
        QVERIFY(!acc.finish()); // nothing left in progress
        QVERIFY(close(acc.walk().xnRms, (0.2 + 0.6) / 2));
    }

    void onlyWalkingSamplesCount() {
        PerformanceAccumulator acc;
        // Standing before the walk: big errors that must not count.
        for (int j = 0; j < 5; ++j) {
            QVERIFY(!acc.add(walking(0, 1.0, 0.0, 1.0, LoopState::Standing)));
        }
        acc.add(walking(1, 0.01, 0.0, 0.0));
        acc.add(walking(1, 0.01, 0.0, 0.0, LoopState::Stopping)); // stopping finishes the step
        // A fall: the loop holds; that sample finishes step 1 and does not count.
        const auto done = acc.add(walking(1, 0.5, 0.0, 0.5, LoopState::Holding));
        QVERIFY(done.has_value());
        QCOMPARE(done->samples, std::size_t{2});
        QVERIFY(close(done->xnRms, 0.01 / kXs));
        QVERIFY(close(done->nmRms_deg, 0.0));
        QVERIFY(!acc.finish());
    }

    void noStepGivesNaN() {
        const WalkIndexes w = performanceIndexes({});
        QVERIFY(w.steps.empty());
        QVERIFY(std::isnan(w.xnRms));
        QVERIFY(std::isnan(w.nmRms_deg));
    }

    void sensorXMustBeAPositiveLength() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PerformanceAccumulator(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PerformanceAccumulator(-0.047));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PerformanceAccumulator(std::nan("")));
    }
};

QTEST_APPLESS_MAIN(TestPerformanceMetrics)
#include "tst_PerformanceMetrics.moc"
