// zmpctl svr against the teacher's analytic law and against libsvm's own tools run as real
// processes (svm-train, svm-scale, svm-predict from libsvm-tools): training, prediction,
// scaling files, info, and the exit codes of bad input.
#include "tst_ProgramRun.h"

#include <QCryptographicHash>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace {

using Run = zmp::test::ProgramTextRun;
using zmp::test::zmpctlText;

Run run(const QString& program, const QStringList& arguments, const QByteArray& input = {}) {
    zmp::test::ProgramOptions options;
    options.input = input;
    options.timeout_ms = 30000;
    return zmp::test::asText(zmp::test::runProgram(program, arguments, options));
}

QString tool(const char* name) {
    const QString path = QStandardPaths::findExecutable(QString::fromLatin1(name));
    if (path.isEmpty()) {
        qFatal("%s not found: libsvm-tools is installed by scripts/setup", name);
    }
    return path;
}

// The PD teacher, unfiltered, at a 10 ms period: c = kp e + kd Δe / dt.
double teacher(double e, double de) {
    return -2.0 * e - 0.1 * de / 0.01;
}

struct Sample {
    double e;
    double de;
};

std::vector<Sample> samples(int count, unsigned seed, double reach = 1.0) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> e(-0.02 * reach, 0.02 * reach);
    std::uniform_real_distribution<double> de(-5e-4 * reach, 5e-4 * reach);
    std::vector<Sample> out;
    for (int i = 0; i < count; ++i) {
        out.push_back({e(random), de(random)});
    }
    return out;
}

QString exact(double v) {
    return QString::number(v, 'g', 17);
}

void write(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path));
    f.write(bytes);
}

QByteArray read(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The CSV zmpctl reads, with the teacher's correction when `targets`.
QByteArray csv(const std::vector<Sample>& rows, bool targets) {
    QByteArray text = targets ? "e_m,de_m,correction_rad\n" : "e_m,de_m\n";
    for (const Sample& s : rows) {
        text += (exact(s.e) + "," + exact(s.de)).toUtf8();
        text += targets ? ("," + exact(teacher(s.e, s.de))).toUtf8() : QByteArray();
        text += "\n";
    }
    return text;
}

// The same rows in libsvm's data format ("target 1:e 2:de").
QByteArray libsvmData(const std::vector<Sample>& rows) {
    QByteArray text;
    for (const Sample& s : rows) {
        text +=
            (exact(teacher(s.e, s.de)) + " 1:" + exact(s.e) + " 2:" + exact(s.de) + "\n").toUtf8();
    }
    return text;
}

// The last column of zmpctl svr predict's CSV.
std::vector<double> predictions(const QString& out) {
    std::vector<double> values;
    const QStringList lines = out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    for (qsizetype i = 1; i < lines.size(); ++i) {
        values.push_back(lines[i].section(QLatin1Char(','), 2, 2).toDouble());
    }
    return values;
}

std::vector<double> numbersOf(const QByteArray& text) {
    std::vector<double> values;
    for (const QByteArray& line : text.split('\n')) {
        if (!line.trimmed().isEmpty()) {
            values.push_back(line.toDouble());
        }
    }
    return values;
}

// |rho| + sum |coef| of a libsvm model file: for the RBF kernel (values at most 1) a bound of
// the magnitude of any prediction's terms, against which "1e-12 relative" is measured.
double scaleOf(const QString& modelPath) {
    double scale = 0.0;
    bool vectors = false;
    for (const QByteArray& line : read(modelPath).split('\n')) {
        if (line.startsWith("rho ")) {
            scale += std::abs(line.mid(4).toDouble());
        } else if (line == "SV") {
            vectors = true;
        } else if (vectors && !line.isEmpty()) {
            scale += std::abs(line.split(' ').first().toDouble());
        }
    }
    return scale;
}

} // namespace

class TestSvrCli : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString at(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void trainedModelReproducesTheTeacher() {
        write(at("teach.csv"), csv(samples(400, 1), true));
        write(at("fresh.csv"), csv(samples(200, 2, 0.9), false));
        const Run train =
            zmpctlText({"svr", "train", "--input", at("teach.csv"), "--output", at("pd.svr"), "--c",
                        "100", "--epsilon", "2e-4", "--gamma", "0.5", "--json"});
        QVERIFY2(train.exitCode == 0, qPrintable(train.err));
        const QJsonObject summary = QJsonDocument::fromJson(train.out.toUtf8()).object();
        QCOMPARE(summary.value("rows").toInt(), 400);
        QCOMPARE(summary.value("c").toDouble(), 100.0);
        QVERIFY(summary.value("support_vectors").toInt() > 0);
        for (const char* file : {"pd.svr", "pd.svr.scale", "pd.svr.meta"}) {
            QVERIFY2(QFile::exists(at(file)), file);
        }
        const QByteArray hash =
            QCryptographicHash::hash(read(at("teach.csv")), QCryptographicHash::Sha256).toHex();
        QVERIFY(read(at("pd.svr.meta")).contains("training.sha256=" + hash + "\n"));

        const Run predict =
            zmpctlText({"svr", "predict", "--model", at("pd.svr"), "--input", at("fresh.csv")});
        QVERIFY2(predict.exitCode == 0, qPrintable(predict.err));
        QVERIFY(predict.out.startsWith(QStringLiteral("e_m,de_m,correction_rad\n")));
        const std::vector<double> got = predictions(predict.out);
        const std::vector<Sample> fresh = samples(200, 2, 0.9);
        QCOMPARE(got.size(), fresh.size());
        for (std::size_t i = 0; i < fresh.size(); ++i) {
            const double expected = teacher(fresh[i].e, fresh[i].de);
            QVERIFY2(
                std::abs(got[i] - expected) <= 3e-4,
                qPrintable(QStringLiteral("row %1: %2 vs %3").arg(i).arg(got[i]).arg(expected)));
        }
        // The same rows on standard input give the same output.
        const Run piped =
            zmpctlText({"svr", "predict", "--model", at("pd.svr")}, read(at("fresh.csv")));
        QCOMPARE(piped.out, predict.out);
    }

    void gridSearchReportsEveryPoint() {
        const std::vector<Sample> rows = samples(90, 3);
        write(at("small.csv"), csv(rows, true));
        const Run train = zmpctlText({"svr", "train", "--input", at("small.csv"), "--output",
                                      at("grid.svr"), "--grid", "--folds", "3", "--json"});
        QVERIFY2(train.exitCode == 0, qPrintable(train.err));
        // The default grid: 4 C x 2 epsilon x 4 gamma, each reported when its 3 folds are done.
        QCOMPARE(train.err.count(QStringLiteral("cv mse")), 32);
        const QJsonObject summary = QJsonDocument::fromJson(train.out.toUtf8()).object();
        QVERIFY(summary.contains("cv_mse_rad2"));
        // C's factors are of the targets' standard deviation (docs/controller.md), computed
        // here from the rows written.
        double mean = 0.0, squares = 0.0;
        for (const Sample& r : rows) {
            mean += teacher(r.e, r.de) / static_cast<double>(rows.size());
        }
        for (const Sample& r : rows) {
            squares += std::pow(teacher(r.e, r.de) - mean, 2);
        }
        const double spread = std::sqrt(squares / static_cast<double>(rows.size() - 1));
        const double c = summary.value("c").toDouble();
        constexpr std::array<double, 4> factors{0.1, 1.0, 10.0, 100.0};
        QVERIFY2(std::any_of(factors.begin(), factors.end(),
                             [&](double f) { return std::abs(c - f * spread) <= 1e-9 * c; }),
                 qPrintable(QStringLiteral("C %1, targets' spread %2").arg(c).arg(spread)));
        const QByteArray meta = read(at("grid.svr.meta"));
        QVERIFY(meta.contains("selection=cross-validation\n"));
        QVERIFY(meta.contains("cv.folds=3\n"));
    }

    // Models trained by svm-train itself (epsilon- and nu-SVR): zmpctl's predictions against
    // svm-predict's, which it prints with 17 digits.
    void predictionsEqualSvmPredict_data() {
        QTest::addColumn<QString>("type");
        QTest::newRow("epsilon-SVR (-s 3)") << QStringLiteral("3");
        QTest::newRow("nu-SVR (-s 4)") << QStringLiteral("4");
    }

    void predictionsEqualSvmPredict() {
        QFETCH(QString, type);
        const std::vector<Sample> training = samples(300, 4), fresh = samples(300, 5, 1.3);
        write(at("train.txt"), libsvmData(training));
        write(at("test.txt"), libsvmData(fresh));
        write(at("test.csv"), csv(fresh, false));
        const Run train = run(tool("svm-train"), {"-s", type, "-t", "2", "-g", "3000", "-c", "10",
                                                  "-p", "0.001", at("train.txt"), at("ref.svr")});
        QVERIFY2(train.exitCode == 0, qPrintable(train.err));
        const Run reference =
            run(tool("svm-predict"), {at("test.txt"), at("ref.svr"), at("ref.out")});
        QVERIFY2(reference.exitCode == 0, qPrintable(reference.err));
        const Run ours =
            zmpctlText({"svr", "predict", "--model", at("ref.svr"), "--input", at("test.csv")});
        QVERIFY2(ours.exitCode == 0, qPrintable(ours.err));
        const std::vector<double> expected = numbersOf(read(at("ref.out")));
        const std::vector<double> actual = predictions(ours.out);
        QCOMPARE(actual.size(), expected.size());
        const double scale = scaleOf(at("ref.svr"));
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QVERIFY2(
                std::abs(actual[i] - expected[i]) <= 1e-12 * scale,
                qPrintable(
                    QStringLiteral("row %1: %2 vs %3").arg(i).arg(actual[i]).arg(expected[i])));
        }
    }

    // Our scaling file is the one svm-scale -s writes for the same data, byte for byte; and a
    // model trained by svm-train on svm-scale's output predicts through zmpctl --scale as
    // svm-predict does on svm-scale -r's output (to the 6 digits svm-scale prints).
    void scalingIsSvmScales() {
        const std::vector<Sample> training = samples(200, 6), fresh = samples(100, 7, 1.2);
        write(at("s-train.csv"), csv(training, true));
        write(at("s-train.txt"), libsvmData(training));
        write(at("s-test.txt"), libsvmData(fresh));
        write(at("s-test.csv"), csv(fresh, false));
        QCOMPARE(zmpctlText({"svr", "train", "--input", at("s-train.csv"), "--output", at("s.svr"),
                             "--quiet"})
                     .exitCode,
                 0);
        const Run scale = run(tool("svm-scale"), {"-s", at("range"), at("s-train.txt")});
        QVERIFY2(scale.exitCode == 0, qPrintable(scale.err));
        QCOMPARE(read(at("s.svr.scale")), read(at("range")));

        write(at("s-train.scaled"), scale.out.toUtf8());
        const Run testScaled = run(tool("svm-scale"), {"-r", at("range"), at("s-test.txt")});
        write(at("s-test.scaled"), testScaled.out.toUtf8());
        QCOMPARE(run(tool("svm-train"),
                     {"-s", "3", "-c", "10", "-p", "0.001", at("s-train.scaled"), at("s2.svr")})
                     .exitCode,
                 0);
        QCOMPARE(
            run(tool("svm-predict"), {at("s-test.scaled"), at("s2.svr"), at("s2.out")}).exitCode,
            0);
        const Run ours = zmpctlText({"svr", "predict", "--model", at("s2.svr"), "--scale",
                                     at("range"), "--input", at("s-test.csv")});
        QVERIFY2(ours.exitCode == 0, qPrintable(ours.err));
        const std::vector<double> expected = numbersOf(read(at("s2.out")));
        const std::vector<double> actual = predictions(ours.out);
        QCOMPARE(actual.size(), expected.size());
        // svm-scale prints 6 significant digits (5e-6 relative); gamma 0.5 and distances of at
        // most 2.8 make a prediction move by at most 2 gamma 2.8 5e-6 of sum |coef|.
        const double tolerance = 1.5e-5 * scaleOf(at("s2.svr"));
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QVERIFY2(
                std::abs(actual[i] - expected[i]) <= tolerance,
                qPrintable(
                    QStringLiteral("row %1: %2 vs %3").arg(i).arg(actual[i]).arg(expected[i])));
        }
    }

    void infoDescribesTheModel() {
        const Run info = zmpctlText({"svr", "info", "--model", at("pd.svr"), "--json"});
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).object();
        QCOMPARE(o.value("kernel").toString(), QStringLiteral("rbf"));
        QCOMPARE(o.value("svm_type").toString(), QStringLiteral("epsilon_svr"));
        QCOMPARE(o.value("gamma").toDouble(), 0.5);
        QCOMPARE(o.value("features").toInt(), 2);
        QCOMPARE(o.value("sidecar.training.rows").toString(), QStringLiteral("400"));
        QCOMPARE(o.value("sidecar.c").toString(), QStringLiteral("100"));
        QVERIFY(o.value("scale").toString().endsWith(QStringLiteral("pd.svr.scale")));
        const QByteArray model = read(at("pd.svr"));
        const qsizetype at = model.indexOf("total_sv ");
        QCOMPARE(o.value("support_vectors").toInt(),
                 model.mid(at + 9, model.indexOf('\n', at) - at - 9).toInt());

        const Run text = zmpctlText({"svr", "info", "--model", this->at("ref.svr")});
        QCOMPARE(text.exitCode, 0);
        QVERIFY(text.out.contains(QRegularExpression(QStringLiteral("^kernel +rbf$"),
                                                     QRegularExpression::MultilineOption)));
        QVERIFY(text.out.contains(QRegularExpression(QStringLiteral("^sidecar *$"),
                                                     QRegularExpression::MultilineOption)));
    }

    void badInputGetsItsExitCode_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");
        const QString missing = QStringLiteral("/nonexistent/zmp/none.svr");
        QTest::newRow("no action") << QStringList{"svr"} << 2 << "an action is needed";
        QTest::newRow("unknown action") << QStringList{"svr", "fit"} << 2 << "unknown action 'fit'";
        QTest::newRow("train without input") << QStringList{"svr", "train", "--output", "x.svr"}
                                             << 2 << "--input or --from-session is required";
        QTest::newRow("grid and c")
            << QStringList{"svr",   "train",  "--input", "a.csv", "--output",
                           "x.svr", "--grid", "--c",     "1"}
            << 2 << "do not give --c with it";
        QTest::newRow("folds without grid")
            << QStringList{"svr", "train", "--input", "a.csv", "--output", "x.svr", "--folds", "3"}
            << 2 << "--folds needs --grid";
        QTest::newRow("zero C") << QStringList{"svr",      "train", "--input", "a.csv",
                                               "--output", "x.svr", "--c",     "0"}
                                << 2 << "--c must be > 0";
        QTest::newRow("bad kernel") << QStringList{"svr",      "train", "--input",  "a.csv",
                                                   "--output", "x.svr", "--kernel", "gauss"}
                                    << 2 << "--kernel: 'gauss' is not one of";
        QTest::newRow("missing model") << QStringList{"svr", "predict", "--model", missing} << 5
                                       << "cannot open /nonexistent/zmp/none.svr";
        QTest::newRow("missing input")
            << QStringList{"svr", "train", "--input", "/nonexistent/t.csv", "--output", "x.svr"}
            << 5 << "cannot open /nonexistent/t.csv";
        QTest::newRow("predict without model")
            << QStringList{"svr", "predict"} << 2 << "--model is required";
    }

    void badInputGetsItsExitCode() {
        QFETCH(QStringList, arguments);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        const Run r = zmpctlText(arguments);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }

    void badFilesGetTheirPlace() {
        write(at("bad.csv"), "e_m,de_m,correction_rad\n0.01,0.001,0.02\n0.01,oops,0.02\n");
        Run r = zmpctlText({"svr", "train", "--input", at("bad.csv"), "--output", at("x.svr")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(at("bad.csv") + ":3: column de_m: 'oops' is not a finite number"),
                 qPrintable(r.err));

        QByteArray model = read(at("pd.svr"));
        write(at("cut.svr"), model.left(model.indexOf("SV\n") + 3) + "0.5 1:0.1 2:");
        r = zmpctlText({"svr", "predict", "--model", at("cut.svr"), "--input", at("fresh.csv")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(at("cut.svr") + ":"), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("is not a finite number")), qPrintable(r.err));

        r = zmpctlText({"svr", "info", "--model", at("pd.svr"), "--scale", at("bad.csv")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(at("bad.csv") + ":1: expected 'x' (or 'y')"), qPrintable(r.err));

        r = zmpctlText({"svr", "train", "--input", at("teach.csv"), "--output",
                        at("no/such/dir/m.svr"), "--quiet"});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains(QStringLiteral("cannot write")), qPrintable(r.err));
    }

    void helpExitsZero() {
        Run r = zmpctlText({"svr", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains(QStringLiteral("predict")));
        r = zmpctlText({"svr", "train", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains(QStringLiteral("zmpctl svr train")));
        QVERIFY(r.out.contains(QStringLiteral("--grid")));
    }
};

QTEST_GUILESS_MAIN(TestSvrCli)
#include "tst_SvrCli.moc"
