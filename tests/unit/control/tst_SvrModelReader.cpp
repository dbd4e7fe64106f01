// Our libsvm model parser on malformed, truncated, inconsistent and absurd files: each gets an
// InputError naming the place ("source:line:") and the problem, never a crash.
#include "control/Errors.h"
#include "control/SvrModelReader.h"

#include <QTemporaryDir>
#include <QtTest>

#include <sstream>

using namespace zmp::control;

namespace {

const char* const kHeader = "svm_type epsilon_svr\n"
                            "kernel_type rbf\n"
                            "gamma 0.5\n"
                            "nr_class 2\n"
                            "total_sv 2\n"
                            "rho 0.125\n"
                            "SV\n";
const char* const kVectors = "0.5 1:0.25 2:-1\n"
                             "-0.75 1:1 2:0.5\n";

QString errorOf(const std::string& text, const SvrModelLimits& limits = {}) {
    std::istringstream in(text);
    try {
        readSvrModel(in, "m.svr", limits);
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return QStringLiteral("(no error)");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) {
        qFatal("test text has no '%s'", from.c_str());
    }
    return text.replace(at, from.size(), to);
}

} // namespace

class TestSvrModelReader : public QObject {
    Q_OBJECT
private slots:
    void readsAValidModel() {
        std::istringstream in(std::string(kHeader) + kVectors);
        const SvrModel model = readSvrModel(in, "m.svr");
        QCOMPARE(model.supportVectorCount(), Eigen::Index(2));
        QCOMPARE(model.dimension(), Eigen::Index(2));
        QCOMPARE(model.rho(), 0.125);
        QCOMPARE(model.kernel().gamma, 0.5);
        QCOMPARE(model.supportVectors()(0, 1), -1.0);
        QCOMPARE(model.coefficients()(1), -0.75);
        // f(x) = 0.5 exp(-0.5 |x - s1|^2) - 0.75 exp(-0.5 |x - s2|^2) - rho, at x = s1:
        const double x[] = {0.25, -1.0};
        const double expected = 0.5 - 0.75 * std::exp(-0.5 * (0.75 * 0.75 + 1.5 * 1.5)) - 0.125;
        QVERIFY(std::abs(model.predict(x) - expected) <= 1e-15);
    }

    void acceptsCrLfAndTrailingBlankLines() {
        std::string text = std::string(kHeader) + kVectors + "\n\n";
        std::string crlf;
        for (const char c : text) {
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        }
        std::istringstream in(crlf);
        QCOMPARE(readSvrModel(in, "m.svr").supportVectorCount(), Eigen::Index(2));
    }

    void sparseVectorsAreDense() {
        std::istringstream in(std::string(kHeader) + "1 3:2\n-1 1:4\n");
        const SvrModel model = readSvrModel(in, "m.svr");
        QCOMPARE(model.dimension(), Eigen::Index(3));
        QCOMPARE(model.supportVectors()(0, 0), 0.0);
        QCOMPARE(model.supportVectors()(0, 2), 2.0);
        QCOMPARE(model.supportVectors()(1, 0), 4.0);
    }

    void rejectsWithPlaceAndReason_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        const std::string good = std::string(kHeader) + kVectors;
        const auto row = [](const char* name, const std::string& text, const char* expected) {
            QTest::newRow(name) << QString::fromStdString(text) << QString::fromUtf8(expected);
        };
        row("empty file", "", "m.svr: empty file");
        row("header only", "svm_type epsilon_svr\nkernel_type rbf\n",
            "m.svr: truncated: the header ends at line 2 without the 'SV' line");
        row("truncated vectors", std::string(kHeader) + "0.5 1:0.25 2:-1\n",
            "m.svr: truncated: 1 of 2 support vectors (total_sv at line 5)");
        row("truncated mid-number", std::string(kHeader) + "0.5 1:0.25 2:-1\n-0.75 1:",
            "m.svr:9: support vector 2: value in '1:' is not a finite number");
        row("too many vectors", good + "1 1:1\n",
            "m.svr:10: more support vectors than total_sv 2 (line 5)");
        row("blank line inside", std::string(kHeader) + "0.5 1:0.25\n\n-0.75 1:1\n",
            "m.svr:10: blank line among the support vectors (line 9)");
        row("unknown kernel", replaced(good, "kernel_type rbf", "kernel_type gaussian"),
            "m.svr:2: unknown kernel_type 'gaussian'");
        row("precomputed kernel", replaced(good, "kernel_type rbf", "kernel_type precomputed"),
            "m.svr:2: precomputed kernels are not supported");
        row("classifier", replaced(good, "svm_type epsilon_svr", "svm_type c_svc"),
            "m.svr:1: svm_type 'c_svc' is not a regression model");
        row("unknown svm type", replaced(good, "svm_type epsilon_svr", "svm_type magic"),
            "m.svr:1: unknown svm_type 'magic'");
        row("nr_class 3", replaced(good, "nr_class 2", "nr_class 3"),
            "m.svr:4: 'nr_class 3': a regression model has nr_class 2");
        row("two rho values", replaced(good, "rho 0.125", "rho 0.125 0.5"),
            "m.svr:6: 'rho' takes one value, got 2");
        row("bad rho", replaced(good, "rho 0.125", "rho 0.1.2"),
            "m.svr:6: rho: '0.1.2' is not a finite number");
        row("nan coefficient", replaced(good, "0.5 1:0.25", "nan 1:0.25"),
            "m.svr:8: support vector 1: coefficient 'nan' is not a finite number");
        row("infinite value", replaced(good, "2:0.5", "2:inf"),
            "m.svr:9: support vector 2: value in '2:inf' is not a finite number");
        row("missing gamma", replaced(good, "gamma 0.5\n", ""),
            "m.svr: missing header line 'gamma'");
        row("missing total_sv", replaced(good, "total_sv 2\n", ""),
            "m.svr: missing header line 'total_sv'");
        row("missing svm_type", replaced(good, "svm_type epsilon_svr\n", ""),
            "m.svr: missing header line 'svm_type'");
        row("poly without degree",
            replaced(replaced(good, "kernel_type rbf", "kernel_type polynomial"), "gamma 0.5",
                     "gamma 0.5\ncoef0 1"),
            "m.svr: missing header line 'degree'");
        row("negative degree",
            replaced(replaced(good, "kernel_type rbf", "kernel_type polynomial"), "gamma 0.5",
                     "degree -2\ngamma 0.5\ncoef0 1"),
            "m.svr:3: degree: '-2' is not a whole number in [0, 1000000]");
        row("unknown header line", replaced(good, "nr_class 2", "nr_class 2\nweights 3"),
            "m.svr:5: unknown header line 'weights'");
        row("repeated header line", replaced(good, "gamma 0.5", "gamma 0.5\ngamma 0.6"),
            "m.svr:4: 'gamma' given twice");
        row("header key without value", replaced(good, "gamma 0.5", "gamma"),
            "m.svr:3: 'gamma' has no value");
        row("classifier labels", replaced(good, "rho 0.125", "rho 0.125\nlabel 1 -1"),
            "m.svr:7: 'label' belongs to a classifier, not to a regression model");
        row("text after SV", replaced(good, "SV\n", "SV 3\n"),
            "m.svr:7: unexpected text after 'SV'");
        row("negative total", replaced(good, "total_sv 2", "total_sv -4"),
            "m.svr:5: total_sv: '-4' is not a whole number >= 0");
        row("absurd total", replaced(good, "total_sv 2", "total_sv 900000000000"),
            "m.svr:5: total_sv 900000000000 is absurd (limit 10000000)");
        row("absurd index", replaced(good, "2:0.5", "2000000000:0.5"),
            "m.svr:9: support vector 2: feature index 2000000000 is absurd (limit 4096)");
        row("index overflow", replaced(good, "2:0.5", "99999999999999999999:0.5"),
            "m.svr:9: support vector 2: index in '99999999999999999999:0.5' is not a whole "
            "number >= 1");
        row("index zero", replaced(good, "1:1 ", "0:1 "),
            "m.svr:9: support vector 2: index in '0:1' is not a whole number >= 1");
        row("indices out of order", replaced(good, "1:1 2:0.5", "2:0.5 1:1"),
            "m.svr:9: support vector 2: feature index 1 after 2 (indices must increase)");
        row("repeated index", replaced(good, "1:1 2:0.5", "1:1 1:0.5"),
            "m.svr:9: support vector 2: feature index 1 after 1 (indices must increase)");
        row("two coefficients", replaced(good, "0.5 1:0.25", "0.5 0.25 1:0.25"),
            "m.svr:8: support vector 1: '0.25' is not index:value");
        row("bad value", replaced(good, "1:0.25", "1:x"),
            "m.svr:8: support vector 1: value in '1:x' is not a finite number");
        row("binary garbage",
            std::string("\x7f"
                        "ELF\x02\x01\x01",
                        7) +
                "\n",
            "m.svr:1: unknown header line '\\x7fELF\\x02\\x01\\x01'");
    }

    void rejectsWithPlaceAndReason() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const QString error = errorOf(text.toStdString());
        QVERIFY2(error.startsWith(expected), qPrintable(error));
    }

    // A model too big for memory is refused before it is allocated.
    void rejectsModelsTooLargeForMemory() {
        SvrModelLimits limits;
        limits.maxDenseValues = 1000;
        std::string text = "svm_type nu_svr\nkernel_type linear\nnr_class 2\ntotal_sv 3\n"
                           "rho 0\nSV\n1 1:1\n1 600:1\n1 2:1\n";
        QCOMPARE(errorOf(text, limits),
                 QStringLiteral("m.svr:8: the model is absurdly large: 2 support vectors of 600 "
                                "features"));
    }

    void missingFilesAreFileErrors() {
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(
            FileError, loadSvrModel(dir.filePath(QStringLiteral("none.svr")).toStdString()));
        QVERIFY_THROWS_EXCEPTION(FileError, loadSvrModel(dir.path().toStdString()));
        try {
            loadSvrModel(dir.filePath(QStringLiteral("none.svr")).toStdString());
        } catch (const FileError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("none.svr")), e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestSvrModelReader)
#include "tst_SvrModelReader.moc"
