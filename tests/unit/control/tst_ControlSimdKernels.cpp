// The vectorised kernels of the SVR evaluation, every variant this processor runs: the exp
// against the C library's, the fused RBF sum against the sum written out with std::exp.
#include "control/SimdKernels.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace zmp::control;

namespace {

// One data row per instruction set this processor runs.
void addIsaRows() {
    QTest::addColumn<int>("isa");
    for (const SimdIsa isa : supportedSimdIsas()) {
        QTest::newRow(std::string(toString(isa)).c_str()) << static_cast<int>(isa);
    }
}

} // namespace

class TestControlSimdKernels : public QObject {
    Q_OBJECT
private slots:
    void agreesWithTheCLibrary_data() { addIsaRows(); }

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
        std::vector<double> y(x.size());
        vectorExp(x, y, static_cast<SimdIsa>(isa));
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
    void outOfRangeArgumentsAreTheCLibrarys_data() { addIsaRows(); }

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
                std::vector<double> x(11, -1.0), y(11);
                x[at] = s;
                vectorExp(x, y, static_cast<SimdIsa>(isa));
                QCOMPARE(y[at], std::exp(s));
                QVERIFY(std::abs(y[(at + 1) % y.size()] - std::exp(-1.0)) <= 1e-16);
            }
        }
        const std::vector<double> x(9, std::nan(""));
        std::vector<double> y(9);
        vectorExp(x, y, static_cast<SimdIsa>(isa));
        for (const double v : y) {
            QVERIFY(std::isnan(v));
        }
    }

    void rbfSumIsTheSumOfItsTerms_data() { addIsaRows(); }

    // Every count around the vector widths, widths 0 to 5, features beyond the width, inputs
    // far enough for some exp arguments to fall below -708 (the slow path).
    void rbfSumIsTheSumOfItsTerms() {
        QFETCH(int, isa);
        std::mt19937 random(11);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        for (std::size_t width = 0; width <= 5; ++width) {
            for (std::size_t count = 0; count <= 37; ++count) {
                for (const double reach : {1.0, 40.0}) {
                    std::vector<double> vectors(width * count), coefficients(count), x(width);
                    for (double& v : vectors) {
                        v = unit(random);
                    }
                    for (double& c : coefficients) {
                        c = unit(random);
                    }
                    for (double& v : x) {
                        v = reach * unit(random);
                    }
                    const double gamma = 0.7, extra = width % 2 == 0 ? 0.0 : 0.3;
                    const RbfTerms terms{vectors.data(), count, width, coefficients.data(), gamma};
                    // Each term may differ by 1e-15 of itself, plus what a last-bit
                    // difference of its squared distance d makes of it: gamma d 1e-16.
                    double expected = 0.0, tolerance = 1e-300;
                    for (std::size_t i = 0; i < count; ++i) {
                        double d = 0.0;
                        for (std::size_t j = 0; j < width; ++j) {
                            d += (vectors[j * count + i] - x[j]) * (vectors[j * count + i] - x[j]);
                        }
                        d += extra;
                        const double term = coefficients[i] * std::exp(-gamma * d);
                        expected += term;
                        tolerance += std::abs(term) * (1e-15 + 1e-15 * gamma * d);
                    }
                    const double actual =
                        rbfWeightedSum(terms, x, extra, static_cast<SimdIsa>(isa));
                    QVERIFY2(std::abs(actual - expected) <= tolerance,
                             qPrintable(QStringLiteral("width %1, count %2, reach %3: %4 vs %5")
                                            .arg(width)
                                            .arg(count)
                                            .arg(reach)
                                            .arg(actual)
                                            .arg(expected)));
                }
            }
        }
    }

    // Fewer features than the model's width: the missing ones are 0.
    void rbfSumPadsShortInputs() {
        const std::vector<double> vectors{0.5, -0.5, 0.25, 1.0}; // two vectors of two features
        const std::vector<double> coefficients{1.0, 2.0};
        const RbfTerms terms{vectors.data(), 2, 2, coefficients.data(), 1.0};
        const std::vector<double> x{0.1};
        const double expected =
            1.0 * std::exp(-(0.4 * 0.4 + 0.25 * 0.25)) + 2.0 * std::exp(-(0.6 * 0.6 + 1.0));
        QVERIFY(std::abs(rbfWeightedSum(terms, x, 0.0) - expected) <= 1e-15);
    }

    void theDefaultIsTheWidestSupported() {
        QVERIFY(bestSimdIsa() == supportedSimdIsas().back());
        QVERIFY(supportedSimdIsas().front() == SimdIsa::Baseline);
        const std::vector<double> x{-1.0, -2.0, -3.0};
        std::vector<double> y(3);
        vectorExp(x, y);
        QVERIFY(std::abs(y[1] - std::exp(-2.0)) <= 1e-16);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 vectorExp(x, std::span<double>(y.data(), 2)));
    }
};

QTEST_APPLESS_MAIN(TestControlSimdKernels)
#include "tst_ControlSimdKernels.moc"
