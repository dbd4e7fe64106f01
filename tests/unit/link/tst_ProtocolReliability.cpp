// The codec on a noisy line (tst_ProtocolNoise.h): no corrupt frame is ever accepted, every
// frame an error touched is lost and nothing else but the frame after a destroyed delimiter;
// the number of frames hit agrees with the binomial law of the error model.
#include "tst_ProtocolNoise.h"

#include <QtTest>

#include <cmath>

using namespace zmp::link::test;

class TestProtocolReliability : public QObject {
    Q_OBJECT
private slots:
    void noisyLine_data() {
        QTest::addColumn<int>("model");
        QTest::addColumn<double>("rate");
        QTest::newRow("bit flips, 1e-3") << int(ErrorModel::BitFlip) << 1e-3;
        QTest::newRow("random bytes, 1e-3") << int(ErrorModel::RandomByte) << 1e-3;
        QTest::newRow("bit flips, 2e-2") << int(ErrorModel::BitFlip) << 2e-2;
        QTest::newRow("random bytes, 2e-2") << int(ErrorModel::RandomByte) << 2e-2;
    }

    void noisyLine() {
        QFETCH(int, model);
        QFETCH(double, rate);
        const std::uint64_t frames = 100000;
        const NoiseResult r = runNoise(frames, rate, static_cast<ErrorModel>(model), 42);
        qInfo("%llu frames, %llu byte errors, %llu hit, %llu lost (%llu intact), %llu corrupt "
              "accepted",
              static_cast<unsigned long long>(r.frames),
              static_cast<unsigned long long>(r.byteErrors),
              static_cast<unsigned long long>(r.framesHit), static_cast<unsigned long long>(r.lost),
              static_cast<unsigned long long>(r.intactLost),
              static_cast<unsigned long long>(r.acceptedCorrupt));
        QCOMPARE(r.acceptedCorrupt, std::uint64_t{0});
        QCOMPARE(r.accepted + r.lost, r.frames);
        // A frame touched by an error never arrives intact (frame 0's lead-in byte aside); an
        // untouched frame is lost only after a frame whose delimiter was destroyed.
        QVERIFY(r.lost - r.intactLost + 1 >= r.framesHit);
        QVERIFY(r.lost - r.intactLost <= r.framesHit);
        QVERIFY(r.intactLost <= r.framesHit);
        // Frames of 45 bytes: hit with probability 1 - (1 - p)^45; within 5 standard deviations.
        const double pHit = 1 - std::pow(1 - rate, 45.0);
        const double mean = pHit * static_cast<double>(frames);
        const double sigma = std::sqrt(mean * (1 - pHit));
        QVERIFY2(std::fabs(static_cast<double>(r.framesHit) - mean) < 5 * sigma,
                 qPrintable(QString("%1 hit, expected %2").arg(r.framesHit).arg(mean)));
        QCOMPARE(r.bytes, frames * 45 + 1); // and the lead-in
    }

    void cleanLineLosesNothing() {
        const NoiseResult r = runNoise(10000, 1e-12, ErrorModel::BitFlip, 1);
        QCOMPARE(r.byteErrors, std::uint64_t{0});
        QCOMPARE(r.accepted, std::uint64_t{10000});
        QCOMPARE(r.decoder.seq_gaps, 0u);
    }
};

QTEST_APPLESS_MAIN(TestProtocolReliability)
#include "tst_ProtocolReliability.moc"
