// The vectorised exp of the RBF kernel, every variant this processor runs, against the C
// library's exp.
#include "control/VectorExp.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace zmp::control;

class TestControlVectorExp : public QObject {
    Q_OBJECT
private slots:
    void agreesWithTheCLibrary_data() {
        QTest::addColumn<int>("isa");
        for (const ExpIsa isa : supportedExpIsas()) {
            QTest::newRow(std::string(toString(isa)).c_str()) << static_cast<int>(isa);
        }
    }

    void agreesWithTheCLibrary() {
        QFETCH(int, isa);
        std::mt19937 random(5);
        std::vector<double> x;
        for (const double range : {708.0, 40.0, 1.0, 1e-3}) {
            std::uniform_real_distribution<double> value(-range, std::min(range, 709.0));
            for (int i = 0; i < 20000; ++i) {
                x.push_back(value(random));
            }
        }
        // The ends of each reduction interval, where rounding to n flips.
        for (int n = -1020; n <= 1020; ++n) {
            x.push_back((n + 0.5) * std::numbers::ln2);
            x.push_back(std::nextafter((n + 0.5) * std::numbers::ln2, 0.0));
        }
        x.push_back(0.0);
        x.push_back(-0.0);
        std::vector<double> y = x;
        expInPlace(y, static_cast<ExpIsa>(isa));
        double worst = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (x[i] < -708.0 || x[i] > 709.0) {
                continue;
            }
            const double expected = std::exp(x[i]);
            worst = std::max(worst, std::abs(y[i] - expected) / expected);
        }
        QVERIFY2(worst <= 1e-15, qPrintable(QStringLiteral("worst relative error %1").arg(worst)));
        QCOMPARE(y[x.size() - 1], 1.0);
    }

    // Outside [-708, 709] and for NaN the C library's own answer, denormals included, in any
    // position of a vector.
    void outOfRangeArgumentsAreTheCLibrarys_data() {
        QTest::addColumn<int>("isa");
        for (const ExpIsa isa : supportedExpIsas()) {
            QTest::newRow(std::string(toString(isa)).c_str()) << static_cast<int>(isa);
        }
    }

    void outOfRangeArgumentsAreTheCLibrarys() {
        QFETCH(int, isa);
        const double special[] = {-1e300,
                                  -745.5,
                                  -740.0,
                                  -709.0,
                                  709.5,
                                  710.0,
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity()};
        for (const double s : special) {
            for (std::size_t at = 0; at < 11; ++at) {
                std::vector<double> v(11, -1.0);
                v[at] = s;
                expInPlace(v, static_cast<ExpIsa>(isa));
                QCOMPARE(v[at], std::exp(s));
                QCOMPARE(v[(at + 1) % v.size()], std::exp(-1.0));
            }
        }
        std::vector<double> v(9, std::nan(""));
        expInPlace(v, static_cast<ExpIsa>(isa));
        for (const double y : v) {
            QVERIFY(std::isnan(y));
        }
    }

    void theDefaultIsTheWidestSupported() {
        QVERIFY(bestExpIsa() == supportedExpIsas().back());
        QVERIFY(supportedExpIsas().front() == ExpIsa::Baseline);
        std::vector<double> v{-1.0, -2.0, -3.0};
        expInPlace(v);
        QVERIFY(std::abs(v[1] - std::exp(-2.0)) <= 1e-16);
    }
};

QTEST_APPLESS_MAIN(TestControlVectorExp)
#include "tst_ControlVectorExp.moc"
