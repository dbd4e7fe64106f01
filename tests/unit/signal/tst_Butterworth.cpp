// The Butterworth low-pass against its analytic response |H|² = 1 / (1 + (Ω/Ωc)^(2n)) on the
// pre-warped axis Ω = tan(πf/fs), and against the analogue prototype's step overshoot.
#include "signal/ButterworthDesign.h"
#include "signal/ButterworthLowPass.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace zmp::signal;

namespace {

constexpr double kPi = std::numbers::pi;

double analyticGain2(int order, double f, double fc, double fs) {
    const double ratio = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
    return 1 / (1 + std::pow(ratio, 2 * order));
}

double db(double gain) {
    return 20 * std::log10(gain);
}

/// The frequency whose pre-warped value is `ratio` times the cutoff's.
double warpedMultiple(double ratio, double fc, double fs) {
    return fs / kPi * std::atan(ratio * std::tan(kPi * fc / fs));
}

/// The amplitude of the steady-state output of channel `channel` for a unit sine at f: the
/// projection onto sin and cos over a whole number of periods, after the transient has died.
double measuredGain(ButterworthLowPass& filter, std::size_t channel, double f, double fs) {
    filter.reset();
    const int settle = static_cast<int>(20 * fs);
    const int periods = 50;
    const int n = static_cast<int>(std::round(periods * fs / f));
    double s = 0;
    double c = 0;
    for (int i = 0; i < settle + n; ++i) {
        const double phase = 2 * kPi * f * i / fs;
        const double y = filter.process(channel, std::sin(phase));
        if (i >= settle) {
            s += y * std::sin(phase);
            c += y * std::cos(phase);
        }
    }
    return 2 * std::hypot(s, c) / n;
}

} // namespace

class TestButterworth : public QObject {
    Q_OBJECT
private slots:
    void designMatchesTheAnalyticResponse_data() {
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("cutoff");
        QTest::addColumn<double>("rate");
        for (int order = kMinButterworthOrder; order <= kMaxButterworthOrder; ++order) {
            for (const auto& [fc, fs] :
                 {std::pair{5.0, 100.0}, std::pair{1.0, 1000.0}, std::pair{20.0, 50.0}}) {
                QTest::addRow("n=%d fc=%g fs=%g", order, fc, fs) << order << fc << fs;
            }
        }
    }

    void designMatchesTheAnalyticResponse() {
        QFETCH(int, order);
        QFETCH(double, cutoff);
        QFETCH(double, rate);
        const auto sections = designButterworthLowPass(order, cutoff, rate);
        QCOMPARE(sections.size(), static_cast<std::size_t>((order + 1) / 2));
        // Rounding the coefficients costs about ε / K² near DC (K = tan(π fc / fs)): a1 ≈ −2.
        const double k = std::tan(kPi * cutoff / rate);
        const double tolerance = 1e-14 + 1e-15 / (k * k);
        for (double f = 0; f < rate / 2; f += rate / 997) {
            const double gain2 = std::norm(response(sections, f, rate));
            const double expected = analyticGain2(order, f, cutoff, rate);
            QVERIFY2(std::abs(gain2 - expected) < tolerance,
                     qPrintable(QStringLiteral("f=%1: %2").arg(f).arg(gain2 - expected)));
        }
    }

    void secondOrderUnitDcMinus3dBAndMinus40dBPerDecade() {
        const double fs = 1000;
        const double fc = 5;
        const auto h = designButterworthLowPass(2, fc, fs);
        QVERIFY(std::abs(std::abs(response(h, 0, fs)) - 1) < 1e-11);
        QVERIFY(std::abs(db(std::abs(response(h, fc, fs))) - (-3.0103)) < 1e-4);
        // A decade apart on the pre-warped axis, well above the cutoff: −40 dB.
        const double g10 = std::abs(response(h, warpedMultiple(10, fc, fs), fs));
        const double g100 = std::abs(response(h, warpedMultiple(100, fc, fs), fs));
        QVERIFY2(std::abs(db(g100) - db(g10) + 40) < 0.01, QByteArray::number(db(g100) - db(g10)));
        // On the plain frequency axis too, where fc ≪ f ≪ fs/2 (warping is small there).
        const auto low = designButterworthLowPass(2, 1, fs);
        const double slope =
            db(std::abs(response(low, 50, fs))) - db(std::abs(response(low, 5, fs)));
        QVERIFY2(std::abs(slope + 40) < 0.25, QByteArray::number(slope));
    }

    void streamingFollowsTheAnalyticGainOnEachChannel() {
        const double fs = 200;
        const double fc = 8;
        ButterworthLowPass filter(2, fc, fs, 3);
        const std::array<double, 3> freqs{1.0, 8.0, 40.0};
        for (std::size_t ch = 0; ch < 3; ++ch) {
            const double g = measuredGain(filter, ch, freqs[ch], fs);
            const double expected = std::sqrt(analyticGain2(2, freqs[ch], fc, fs));
            QVERIFY2(
                std::abs(g - expected) < 1e-6,
                qPrintable(QStringLiteral("%1 Hz: %2 vs %3").arg(freqs[ch]).arg(g).arg(expected)));
        }
    }

    void channelsKeepTheirOwnState() {
        ButterworthLowPass together(2, 5, 100, 2);
        ButterworthLowPass alone0(2, 5, 100, 1);
        ButterworthLowPass alone1(2, 5, 100, 1);
        for (int i = 0; i < 300; ++i) {
            const std::array<double, 2> in{std::sin(0.1 * i), i % 7 == 0 ? 5.0 : -1.0};
            std::array<double, 2> out{};
            together.process(in, out);
            QCOMPARE(out[0], alone0.process(0, in[0]));
            QCOMPARE(out[1], alone1.process(0, in[1]));
        }
    }

    void stepOvershootIsTheAnaloguePrototypes() {
        // The second-order Butterworth has ζ = 1/√2: overshoot exp(−πζ/√(1−ζ²)) = e^−π ≈ 4.32 %.
        // With fc ≪ fs the bilinear filter is close to its prototype.
        ButterworthLowPass filter(2, 1, 2000, 1);
        double peak = 0;
        for (int i = 0; i < 20000; ++i) {
            peak = std::max(peak, filter.process(0, 1.0));
        }
        QVERIFY2(std::abs(peak - (1 + std::exp(-kPi))) < 1e-4, QByteArray::number(peak));
        QVERIFY(std::abs(filter.process(0, 1.0) - 1) < 1e-9);
    }

    void resetRestartsAndPrimes() {
        ButterworthLowPass filter(3, 10, 100, 2);
        std::vector<double> first;
        for (int i = 0; i < 50; ++i) {
            first.push_back(filter.process(1, i < 5 ? 1.0 : 0.0));
        }
        filter.reset();
        for (int i = 0; i < 50; ++i) {
            QCOMPARE(filter.process(1, i < 5 ? 1.0 : 0.0), first[static_cast<std::size_t>(i)]);
        }
        // Primed with the first reading, a constant input passes unchanged from the start.
        const std::array<double, 2> level{400.0, -3.5};
        filter.reset(level);
        for (int i = 0; i < 20; ++i) {
            std::array<double, 2> out{};
            filter.process(level, out);
            QVERIFY(std::abs(out[0] - 400.0) < 1e-10);
            QVERIFY(std::abs(out[1] + 3.5) < 1e-12);
        }
    }

    void badDesignsAreRefused() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designButterworthLowPass(0, 5, 100));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designButterworthLowPass(9, 5, 100));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designButterworthLowPass(2, 50, 100));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designButterworthLowPass(2, 0, 100));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designButterworthLowPass(2, 5, -1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designButterworthLowPass(2, NAN, 100));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ButterworthLowPass(2, 5, 100, 0));
    }
};

QTEST_APPLESS_MAIN(TestButterworth)
#include "tst_Butterworth.moc"
