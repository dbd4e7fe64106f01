// Estimation (core/estimation): eqs. 9-10 on hand-built and synthetic walks, eq. 6 on CoM
// trajectories, and the H law's least-squares line against Table 1 and eq. 11.
#include "tst_ReferenceOracle.h"

#include "estimation/AlphaFromCom.h"
#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"
#include "estimation/SwingEstimate.h"
#include "gait/Reference.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace zmp;
using estimation::SwingSample;

namespace {

constexpr double kXs = 0.047;

// Single-support ZMP of steps 1..4 of a reference, sampled at 1 kHz, in the foot's frame.
std::vector<SwingSample> swingOf(const gait::ReferenceParameters& p) {
    const gait::Reference r(p);
    std::vector<SwingSample> samples;
    for (int i = 500; i <= 5500; ++i) {
        const gait::Reference::Point pt = r.at(i * 0.001);
        if (pt.gait.phase == gait::Phase::Single && pt.gait.step >= 1 && pt.gait.step <= 4) {
            samples.push_back({pt.gait.step, pt.foot.zmp});
        }
    }
    return samples;
}

} // namespace

class TestEstimation : public QObject {
    Q_OBJECT
private slots:
    void swingByHand() {
        // Step 1 spans [-0.3, 0.5] X_S, step 2 [-0.2, 0.6] X_S (samples out of order):
        // alpha_e = (0.2 + 0.4) / (2 (0.8 + 0.8)) = 0.1875, H_e = (1.6 / 2) / 2 = 0.4.
        const std::vector<SwingSample> samples{{2, 0.1 * kXs},  {1, -0.3 * kXs}, {1, 0.5 * kXs},
                                               {2, -0.2 * kXs}, {1, 0.0},        {2, 0.6 * kXs},
                                               {1, 0.2 * kXs}};
        const estimation::SwingEstimate e = estimation::estimateSwing(samples, kXs);
        QCOMPARE(e.steps, 2);
        QVERIFY(std::fabs(*e.alphaE - 0.1875) < 1e-12);
        QVERIFY(std::fabs(e.hE - 0.4) < 1e-12);
        QCOMPARE(e.beyondXs, 0);
    }

    void staticGaitHasNoAlpha() {
        const std::vector<SwingSample> samples{{0, 0.01}, {0, 0.01}, {1, -0.002}};
        const estimation::SwingEstimate e = estimation::estimateSwing(samples, kXs);
        QVERIFY(!e.alphaE);
        QCOMPARE(e.hE, 0.0);
        QCOMPARE(e.steps, 2);
    }

    void samplesBeyondTheSensorsAreCounted() {
        const std::vector<SwingSample> samples{{0, 0.05}, {0, -0.01}, {0, -0.048}};
        QCOMPARE(estimation::estimateSwing(samples, kXs).beyondXs, 2);
    }

    void badSwingInput() {
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::estimateSwing({}, kXs));
        const std::vector<SwingSample> nan{{0, NAN}};
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::estimateSwing(nan, kXs));
        const std::vector<SwingSample> one{{0, 0.01}};
        QVERIFY_THROWS_EXCEPTION(gait::ParameterError, estimation::estimateSwing(one, 0.0));
    }

    void swingOfTheProposedReference_data() {
        QTest::addColumn<double>("alpha");
        QTest::addColumn<double>("h");
        QTest::newRow("paper's alpha, T_s = 2 s") << 0.1 << 0.45;
        QTest::newRow("robot's alpha_e, T_s = 1.8 s") << 0.125 << 0.476;
        QTest::newRow("backward shift") << -0.2 << 0.9;
    }
    void swingOfTheProposedReference() {
        // In single support the proposed ZMP runs from alpha B H - b H (1 - 2/DSP) to
        // alpha B H + b H (1 - 2/DSP) (foot frame), so eq. 9 gives alpha B / (2 b (1 - 2/DSP))
        // and eq. 10 gives b H (1 - 2/DSP) / X_S; referenceEquivalent undoes both.
        QFETCH(double, alpha);
        QFETCH(double, h);
        gait::ReferenceParameters p;
        p.alpha = alpha;
        p.constantH = h;
        const estimation::SwingEstimate e = estimation::estimateSwing(swingOf(p), kXs);
        QCOMPARE(e.steps, 4);
        const double reach = 0.055 * (1 - 2.0 / 20); // b (1 - 2/DSP)
        // Sampled at 1 ms on a slope of 2 b H / T0: each extreme within 1.1e-4 m of its limit.
        const double tol = 2 * 0.11 * h * 0.001 / kXs;
        QVERIFY2(std::fabs(e.hE - reach * h / kXs) < tol, qPrintable(QString::number(e.hE)));
        QVERIFY2(std::fabs(*e.alphaE - alpha * 0.07 / (2 * reach)) < tol,
                 qPrintable(QString::number(*e.alphaE)));
        const estimation::AlphaH back = estimation::referenceEquivalent(e, p, kXs);
        QVERIFY2(std::fabs(back.alpha - alpha) < 0.01, qPrintable(QString::number(back.alpha)));
        QVERIFY2(std::fabs(back.h - h) < 0.005, qPrintable(QString::number(back.h)));
    }

    void alphaFromTheComAtZero() {
        // Eq. 6 with X_CoM_old(0) from the independent oracle: a CoM alpha*B ahead gives alpha.
        gait::ReferenceParameters p; // B = 0.07, b = 0.055, T0 = 1, omega = 6.02, DSP = 20
        const test::ReferenceOracle kurt(0.07, 1.0, 6.02, 20.0, 0.0, 0.055);
        const double old0 = static_cast<double>(kurt.com(0.0));
        QVERIFY(std::fabs(estimation::alphaFromCom(old0 + 0.1 * 0.07, p) - 0.1) < 1e-12);
        QVERIFY(std::fabs(estimation::alphaFromCom(old0 - 0.02 * 0.07, p) + 0.02) < 1e-12);
        p.stepLength = 0.0;
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::alphaFromCom(old0, p));
    }

    void alphaFromACoMTrajectory() {
        // The shifted reference's CoM (eqs. 4-5) sampled at 100 Hz over three steps recovers
        // its alpha; linear interpolation costs omega^2 |x - p| dt^2 / 8, a few micrometres.
        gait::ReferenceParameters p;
        p.kind = gait::ReferenceKind::Shifted;
        p.alpha = 0.13;
        const gait::Reference shifted(p);
        std::vector<estimation::TimedValue> com;
        for (int i = -43; i <= 317; ++i) {
            const double t = i * 0.01 + 0.003; // no sample exactly on k*T0
            com.push_back({t, shifted.at(t).world.com});
        }
        QVERIFY(std::fabs(estimation::alphaFromCom(com, p) - 0.13) < 1e-4);
        // Misaligned by 0.3 s the CoM no longer gives the shift (the check can fail).
        for (auto& c : com) {
            c.x = shifted.at(c.t + 0.3).world.com;
        }
        QVERIFY(std::fabs(estimation::alphaFromCom(com, p) - 0.13) > 0.05);
    }

    void badCoMTrajectories() {
        const gait::ReferenceParameters p;
        const std::vector<estimation::TimedValue> inside{{0.2, 0.0}, {0.8, 0.01}};
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::alphaFromCom(inside, p));
        const std::vector<estimation::TimedValue> backwards{{0.5, 0.0}, {-0.5, 0.01}};
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError,
                                 estimation::alphaFromCom(backwards, p));
        const std::vector<estimation::TimedValue> none;
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::alphaFromCom(none, p));
    }

    void table1GivesEquation11() {
        // Table 1: (1.8 s, 0.48), (2.4 s, 0.40). The line through them: slope -0.08/0.6,
        // intercept 0.48 + 1.8 * 0.08/0.6 = 0.72. Eq. 11 (-0.13, 0.71) is that line rounded so
        // that it still reproduces Table 1 to its two decimals.
        const std::vector<estimation::HPoint> table1{{1.8, 0.48}, {2.4, 0.40}};
        const estimation::HLawFit fit = estimation::fitHLaw(table1);
        QVERIFY(std::fabs(fit.law.slope - (-0.08 / 0.6)) < 1e-12);
        QVERIFY(std::fabs(fit.law.intercept - 0.72) < 1e-12);
        QVERIFY(fit.residualRms < 1e-12);
        QCOMPARE(fit.points, 2);
        QVERIFY(std::fabs(std::round(fit.law.slope * 100) / 100 - -0.13) < 1e-12);
        const gait::LinearHLaw eq11;
        for (const auto& row : table1) {
            QVERIFY(std::fabs(eq11(row.swingTime) - row.h) <= 0.005);
        }
        for (double ts = 1.5; ts <= 3.0; ts += 0.1) {
            QVERIFY(std::fabs(eq11(ts) - fit.law(ts)) <= 0.01);
        }
    }

    void leastSquaresResidual() {
        // (1, 0), (2, 1), (3, 0): the best line is flat at 1/3, residuals -1/3, 2/3, -1/3.
        const std::vector<estimation::HPoint> points{{1.0, 0.0}, {2.0, 1.0}, {3.0, 0.0}};
        const estimation::HLawFit fit = estimation::fitHLaw(points);
        QVERIFY(std::fabs(fit.law.slope) < 1e-12);
        QVERIFY(std::fabs(fit.law.intercept - 1.0 / 3.0) < 1e-12);
        QVERIFY(std::fabs(fit.residualRms - std::sqrt(2.0 / 9.0)) < 1e-12);
        QVERIFY(!gait::LinearHLaw({0.0, 0.5, 0.0}).zeroSwingTime());
    }

    void recoversAKnownLine() {
        std::vector<estimation::HPoint> points;
        for (double ts = 1.5; ts <= 5.0; ts += 0.25) {
            points.push_back({ts, -0.1 * ts + 0.8});
        }
        const estimation::HLawFit fit = estimation::fitHLaw(points);
        QVERIFY(std::fabs(fit.law.slope + 0.1) < 1e-12);
        QVERIFY(std::fabs(fit.law.intercept - 0.8) < 1e-12);
        QVERIFY(std::fabs(*fit.law.zeroSwingTime() - 8.0) < 1e-10);
    }

    void badHPoints() {
        const std::vector<estimation::HPoint> one{{1.8, 0.48}};
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::fitHLaw(one));
        const std::vector<estimation::HPoint> same{{1.8, 0.48}, {1.8, 0.40}};
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::fitHLaw(same));
        const std::vector<estimation::HPoint> big{{1.8, 1.5}, {2.4, 0.40}};
        try {
            estimation::fitHLaw(big);
            QFAIL("H = 1.5 was accepted");
        } catch (const estimation::EstimationError& e) {
            QVERIFY2(std::string(e.what()).find("point 1: amplitude parameter H") !=
                         std::string::npos,
                     e.what());
        }
        const std::vector<estimation::HPoint> nan{{1.8, 0.4}, {NAN, 0.40}};
        QVERIFY_THROWS_EXCEPTION(estimation::EstimationError, estimation::fitHLaw(nan));
    }
};

QTEST_APPLESS_MAIN(TestEstimation)
#include "tst_Estimation.moc"
