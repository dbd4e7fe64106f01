// Feature scaling as svm-scale defines it, checked against the scaling formula worked by hand,
// and its file format (the one `svm-scale -s` writes), including malformed files.
#include "control/Errors.h"
#include "control/FeatureScaling.h"

#include <QtTest>

#include <sstream>

using namespace zmp::control;

namespace {

FeatureScaling parse(const std::string& text) {
    std::istringstream in(text);
    return readFeatureScaling(in, "s.scale");
}

QString errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return QStringLiteral("(no error)");
}

double scaled(const FeatureScaling& s, std::size_t feature, double value) {
    std::vector<double> raw(feature + 1, 0.0), out(feature + 1, -99.0);
    raw[feature] = value;
    s.apply(raw, out);
    return out[feature];
}

} // namespace

class TestSvrScaling : public QObject {
    Q_OBJECT
private slots:
    void appliesTheLinearMapOfTheFile() {
        const FeatureScaling s =
            parse("y\n-1 1\n-0.5 0.5\nx\n-1 1\n1 -0.047 0.047\n2 -0.01 0.02\n");
        // x' = lower + (upper - lower) (x - min) / (max - min)
        QCOMPARE(scaled(s, 0, -0.047), -1.0);
        QCOMPARE(scaled(s, 0, 0.047), 1.0);
        QVERIFY(std::abs(scaled(s, 0, 0.0)) <= 1e-15);
        QVERIFY(std::abs(scaled(s, 0, 0.0235) - 0.5) <= 1e-15);
        QVERIFY(std::abs(scaled(s, 0, 0.094) - 2.0) <= 1e-15); // beyond max: extrapolated
        QVERIFY(std::abs(scaled(s, 1, 0.005) - 0.0) <= 1e-15);
        QVERIFY(std::abs(scaled(s, 1, -0.04) - (-3.0)) <= 1e-14);
        // y = y_min + (y' - y_lower) (y_max - y_min) / (y_upper - y_lower)
        QCOMPARE(s.unscaleTarget(1.0), 0.5);
        QCOMPARE(s.unscaleTarget(-1.0), -0.5);
        QCOMPARE(s.unscaleTarget(0.5), 0.25);
    }

    void unlistedAndSingleValuedFeaturesScaleToZero() {
        const FeatureScaling s = parse("x\n0 1\n2 1 3\n3 4 4\n");
        QCOMPARE(scaled(s, 0, 5.0), 0.0); // not in the file
        QCOMPARE(scaled(s, 1, 2.0), 0.5);
        QCOMPARE(scaled(s, 2, 4.0), 0.0); // min == max
        QCOMPARE(scaled(s, 3, 1.0), 0.0); // beyond the file's last index
        QCOMPARE(s.unscaleTarget(0.3), 0.3);
    }

    void fitsColumnRangesAndWritesWhatSvmScaleWrites() {
        Eigen::MatrixXd features(3, 3);
        features << 0.1, 5.0, -2.0, //
            -0.3, 5.0, 4.0,         //
            0.2, 5.0, 1.0;
        const FeatureScaling s = FeatureScaling::fit(features, -1.0, 1.0);
        QCOMPARE(s.ranges().size(), std::size_t(2)); // column 2 never varies: left out
        QCOMPARE(s.ranges()[0].index, 1);
        QCOMPARE(s.ranges()[0].min, -0.3);
        QCOMPARE(s.ranges()[0].max, 0.2);
        QCOMPARE(s.ranges()[1].index, 3);
        QCOMPARE(QString::fromStdString(featureScalingText(s)),
                 QStringLiteral("x\n-1 1\n1 -0.29999999999999999 0.20000000000000001\n3 -2 4\n"));
        const Eigen::MatrixXd out = s.apply(features);
        QCOMPARE(out(1, 0), -1.0);
        QCOMPARE(out(2, 0), 1.0);
        QCOMPARE(out(0, 1), 0.0);
        QVERIFY(std::abs(out(2, 2) - 0.0) <= 1e-15);

        const FeatureScaling again = parse(featureScalingText(s));
        QCOMPARE(again.ranges()[0].min, s.ranges()[0].min);
        QCOMPARE(again.ranges()[1].max, s.ranges()[1].max);
    }

    void rejectsMalformedFiles_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        const auto row = [](const char* name, const char* text, const char* expected) {
            QTest::newRow(name) << QString::fromUtf8(text) << QString::fromUtf8(expected);
        };
        row("empty", "", "s.scale: truncated: the 'x' or 'y' line is missing");
        row("wrong first line", "z\n-1 1\n", "s.scale:1: expected 'x' (or 'y'), got 'z'");
        row("no bounds", "x\n", "s.scale: truncated: the 'lower upper' line is missing");
        row("one bound", "x\n-1\n", "s.scale:2: expected 'lower upper', got 1 fields");
        row("lower above upper", "x\n1 -1\n", "s.scale:2: lower must be below upper");
        row("bad bound", "x\n-1 one\n", "s.scale:2: lower upper: 'one' is not a finite number");
        row("short range", "x\n-1 1\n1 0.5\n", "s.scale:3: expected 'index min max', got 2 fields");
        row("index zero", "x\n-1 1\n0 0 1\n",
            "s.scale:3: feature index '0' is not a whole number in [1, 4096]");
        row("absurd index", "x\n-1 1\n99999 0 1\n",
            "s.scale:3: feature index '99999' is not a whole number in [1, 4096]");
        row("out of order", "x\n-1 1\n2 0 1\n1 0 1\n",
            "s.scale:4: feature index 1 after 2 (indices must increase)");
        row("min above max", "x\n-1 1\n1 2 1\n", "s.scale:3: feature 1: min above max");
        row("nan max", "x\n-1 1\n1 0 nan\n", "s.scale:3: max: 'nan' is not a finite number");
        row("truncated y block", "y\n-1 1\n",
            "s.scale: truncated: the 'y_min y_max' line is missing");
        row("y bounds reversed", "y\n1 -1\n0 1\nx\n-1 1\n",
            "s.scale:2: y_lower must be below y_upper");
        row("y without x", "y\n-1 1\n0 1\n1 0 1\n",
            "s.scale:4: expected 'x' (or 'y'), got '1 0 1'");
    }

    void rejectsMalformedFiles() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        QCOMPARE(errorOf(text.toStdString()), expected);
    }
};

QTEST_APPLESS_MAIN(TestSvrScaling)
#include "tst_SvrScaling.moc"
