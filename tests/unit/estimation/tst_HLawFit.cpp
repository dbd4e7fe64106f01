// The H law's least-squares line (eq. 11's shape) on points that broke it (issue 12): points
// of one H give a slope of exactly 0 (it was 1e-16, and a zero swing time of 1e15 s); swing
// times closer than kMinSwingTimeSpread_s are refused as ill-conditioned (two nearly equal
// T_s gave a wrong line); far from that bound, the line through two points is exact.
// Oracle: the line through two points, by hand.
#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"

#include <QtTest>

#include <vector>

using namespace zmp::estimation;

class TestHLawFit : public QObject {
    Q_OBJECT
private slots:
    void aFlatLineIsFlatExactly_data() {
        QTest::addColumn<double>("h");
        for (const double h : {0.1, 0.3, 0.4, 0.41, 0.7, 1.0 / 3.0}) {
            QTest::newRow(qPrintable(QString::number(h))) << h;
        }
    }
    void aFlatLineIsFlatExactly() {
        QFETCH(double, h);
        const std::vector<HPoint> points{{1.55, h}, {1.9, h}, {2.35, h}, {2.6, h},
                                         {3.1, h},  {1.8, h}, {2.4, h},  {3.0, h}};
        const HLawFit fit = fitHLaw(points);
        QVERIFY2(fit.law.slope == 0.0, qPrintable(QString::number(fit.law.slope))); // exactly
        QCOMPARE(fit.law.intercept, h);
        QCOMPARE(fit.residualRms, 0.0);
        QVERIFY(!fit.law.zeroSwingTime());
    }

    void nearlyEqualSwingTimesAreRefused() {
        const std::vector<HPoint> points{{2.0, 0.4}, {2.0 + 1e-10, 0.5}};
        try {
            fitHLaw(points);
            QFAIL("fitted a line through two points 1e-10 s apart");
        } catch (const EstimationError& e) {
            QVERIFY2(std::string(e.what()).find("ill-conditioned") != std::string::npos, e.what());
        }
    }

    void theLineThroughTwoPoints() {
        // Table 1's rows (eq. 11): H = -0.13 T_s + 0.714 through (1.8, 0.48) and (2.4, 0.402).
        const std::vector<HPoint> points{{1.8, 0.48}, {2.4, 0.402}};
        const HLawFit fit = fitHLaw(points);
        QVERIFY(std::abs(fit.law.slope - (0.402 - 0.48) / 0.6) < 1e-12);
        QVERIFY(std::abs(fit.law.intercept - (0.48 - fit.law.slope * 1.8)) < 1e-12);
        QVERIFY(fit.residualRms < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestHLawFit)
#include "tst_HLawFit.moc"
