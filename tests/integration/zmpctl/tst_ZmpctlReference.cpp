// zmpctl reference, estimate and hlaw as scripts see them: CSV and JSON on stdout, messages on
// stderr, exit codes; checked against the paper's figures and analytic values.
#include "tst_ProgramRun.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {

struct Result {
    int code = -1;
    QString out;
    QString err;

    // The CSV's data rows (after the header), split into cells.
    QList<QStringList> rows() const {
        QList<QStringList> all;
        const QStringList lines = out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        for (qsizetype i = 1; i < lines.size(); ++i) {
            all << lines.at(i).split(QLatin1Char(','));
        }
        return all;
    }
    QString header() const { return out.section(QLatin1Char('\n'), 0, 0); }
    QJsonObject json() const { return QJsonDocument::fromJson(out.toUtf8()).object(); }
};

Result zmpctl(const QStringList& arguments) {
    const zmp::test::ProgramTextRun r = zmp::test::zmpctlText(arguments);
    return {r.exitCode, r.out, r.err};
}

double cell(const QList<QStringList>& rows, int row, int column) {
    return rows.at(row).at(column).toDouble();
}

bool near(double a, double b, double tol) {
    return std::fabs(a - b) <= tol;
}

// One tab-free CSV file in a temporary directory.
QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size()) {
        return {};
    }
    return path;
}

} // namespace

class TestZmpctlReference : public QObject {
    Q_OBJECT
private slots:
    void referenceTableMatchesFigure3() {
        const Result r = zmpctl({"reference", "--kind", "kurt"});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.header(), QStringLiteral("t_s,x_zmp_m,x_com_m,step,phase"));
        const auto rows = r.rows();
        QCOMPARE(rows.size(), 3001); // 3 s at 1 kHz, both ends
        QCOMPARE(cell(rows, 3000, 0), 3.0);
        // Fig. 3: X_ZMP_old(0.05) = -0.0495, (0.25) = -0.0275, X_CoM_old(0.25) = -0.0232,
        // X_ZMP_old(1.05) = 0.0205.
        QVERIFY(near(cell(rows, 50, 1), -0.0495, 5e-5));
        QVERIFY(near(cell(rows, 250, 1), -0.0275, 5e-5));
        QVERIFY(near(cell(rows, 250, 2), -0.0232, 5e-5));
        QVERIFY(near(cell(rows, 1050, 1), 0.0205, 5e-5));
        QCOMPARE(rows.at(500).mid(3), QStringList({"0", "single"}));
        QCOMPARE(rows.at(1000).mid(3), QStringList({"1", "double"}));
        // One step later, one step length further: x(t + T0) = x(t) + B.
        for (int i = 0; i < 2000; i += 37) {
            QVERIFY(near(cell(rows, i + 1000, 1) - cell(rows, i, 1), 0.07, 1e-11));
            QVERIFY(near(cell(rows, i + 1000, 2) - cell(rows, i, 2), 0.07, 1e-11));
        }
    }

    void footFrameSeriesAndComHeight() {
        const auto world = zmpctl({"reference", "--kind", "shifted", "--duration", "2"}).rows();
        const auto foot =
            zmpctl({"reference", "--kind", "shifted", "--duration", "2", "--frame", "foot"}).rows();
        const auto series =
            zmpctl({"reference", "--kind", "shifted", "--duration", "2", "--terms", "1000"}).rows();
        const auto height = zmpctl({"reference", "--kind", "shifted", "--duration", "2",
                                    "--com-height", "0.27", "--gravity", "9.81"})
                                .rows();
        const auto omega = zmpctl({"reference", "--kind", "shifted", "--duration", "2", "--omega",
                                   QString::number(std::sqrt(9.81 / 0.27), 'g', 17)})
                               .rows();
        QCOMPARE(world.size(), 2001);
        QCOMPARE(foot.size(), 2001);
        for (int i = 0; i < 2001; i += 13) {
            const double k = cell(world, i, 3);
            QVERIFY(near(cell(world, i, 1) - cell(foot, i, 1), 0.07 * k, 1e-11));
            QVERIFY(near(cell(world, i, 1), cell(series, i, 1), 5e-5)); // Gibbs, 1000 terms
            QVERIFY(near(cell(world, i, 2), cell(series, i, 2), 1e-9));
            QVERIFY(near(cell(height, i, 2), cell(omega, i, 2), 1e-11));
        }
    }

    void badInputIsRefused_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("negative B")
            << QStringList{"reference", "--kind", "kurt", "--step-length", "-0.1"}
            << "--step-length: step length B = -0.1 m is out of range";
        QTest::newRow("DSP 1") << QStringList{"reference", "--kind", "kurt", "--dsp", "1"}
                               << "--dsp: double support parameter DSP";
        QTest::newRow("not a number")
            << QStringList{"reference", "--kind", "kurt", "--omega", "fast"}
            << "--omega: 'fast' is not a finite number";
        QTest::newRow("H 2") << QStringList{"reference", "--kind", "proposed", "--h", "2"}
                             << "--h: amplitude parameter H = 2 is out of range [0, 1]";
        QTest::newRow("H and law")
            << QStringList{"reference", "--kind", "proposed", "--h", "0.5", "--h-slope", "-0.1"}
            << "--h and --h-slope exclude each other";
        QTest::newRow("H and intercept")
            << QStringList{"reference", "--kind", "proposed", "--h", "0.5", "--h-intercept", "0.4"}
            << "--h and --h-intercept exclude each other";
        QTest::newRow("no kind") << QStringList{"reference"} << "--kind is required";
        QTest::newRow("unknown kind")
            << QStringList{"reference", "--kind", "human"} << "'human' is not one of";
        QTest::newRow("omega and height")
            << QStringList{"reference", "--kind", "kurt", "--omega", "6", "--com-height", "0.3"}
            << "--omega and --com-height exclude each other";
        QTest::newRow("too many samples")
            << QStringList{"reference", "--kind", "kurt", "--duration", "3600", "--rate", "100000"}
            << "10 million";
        QTest::newRow("negative terms")
            << QStringList{"reference", "--kind", "kurt", "--terms", "-3"} << "--terms";
        QTest::newRow("one point")
            << QStringList{"hlaw", "--point", "1.8,0.48"} << "two points at least";
        QTest::newRow("malformed") << QStringList{"hlaw", "--point", "1.8", "--point", "2.4,0.4"}
                                   << "--point '1.8': expected T_s,H";
        QTest::newRow("same T_s") << QStringList{"hlaw", "--point", "1.8,0.48", "--point",
                                                 "1.8,0.4"}
                                  << "two different swing times";
        QTest::newRow("H out of range")
            << QStringList{"hlaw", "--point", "1.8,4", "--point", "2.4,0.4"}
            << "point 1: amplitude parameter H = 4";
    }
    void badInputIsRefused() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Result r = zmpctl(arguments);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }

    // The H law is given whole, slope and intercept together (once refused as contradicting
    // each other); a flat law is the constant H it reads as (eq. 11 with a = 0).
    void theHLawIsGivenWhole() {
        const Result law = zmpctl({"reference", "--kind", "proposed", "--h-slope", "0",
                                   "--h-intercept", "0.45", "--duration", "2"});
        QCOMPARE(law.code, 0);
        const Result constant =
            zmpctl({"reference", "--kind", "proposed", "--h", "0.45", "--duration", "2"});
        QCOMPARE(constant.code, 0);
        QCOMPARE(law.rows().size(), 2001);
        QCOMPARE(law.out, constant.out);
    }

    void hLawValidityIsAWarning() {
        const Result r =
            zmpctl({"reference", "--kind", "proposed", "--swing-time", "1.2", "--duration", "0.1"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains(QStringLiteral("warning: --swing-time")), qPrintable(r.err));
        QVERIFY(r.err.contains(QStringLiteral("1.5 s")));
        QCOMPARE(r.rows().size(), 101);
    }

    void estimateByHand() {
        // Step 1's single support spans [-0.3, 0.5] X_S, step 2's [-0.2, 0.6] X_S; the double
        // support rows are ignored: alpha_e = 0.6 / 3.2 = 0.1875, H_e = (1.6 / 2) / 2 = 0.4.
        QTemporaryDir dir;
        const QString path = writeFile(dir, "walk.csv",
                                       "t_s,step,phase,x_zmp_m\n"
                                       "0.0,1,double,0.9\n"
                                       "0.1,1,single,-0.0141\n"
                                       "0.2,1,single,0.0235\n"
                                       "0.3,2,double,-0.9\n"
                                       "0.4,2,single,-0.0094\n"
                                       "\n"
                                       "0.5,2,single,0.0282\n");
        Result r = zmpctl({"estimate", "--input", path});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.header(), QStringLiteral("alpha_e,h_e,steps,xs_m"));
        const auto rows = r.rows();
        QVERIFY(near(cell(rows, 0, 0), 0.1875, 1e-9));
        QVERIFY(near(cell(rows, 0, 1), 0.4, 1e-9));
        QCOMPARE(rows.at(0).at(2), QStringLiteral("2"));
        r = zmpctl({"estimate", "--input", path, "--json", "--xs", "0.094"});
        QCOMPARE(r.code, 0);
        QVERIFY(near(r.json().value("alpha_e").toDouble(), 0.1875, 1e-9)); // X_S cancels
        QVERIFY(near(r.json().value("h_e").toDouble(), 0.2, 1e-9));
        QCOMPARE(r.json().value("steps").toInt(), 2);
    }

    void estimateReadsTheReferencesOwnTable() {
        // The proposed reference (alpha = 0.1, H = 0.45) in the foot frame, 5 s: steps 0..4
        // have whole single supports, from alpha B H - b H (1 - 2/DSP) to alpha B H + ... So
        // alpha_e = alpha B / (2 b (1 - 2/DSP)) = 0.0707 and H_e = b H (1 - 2/DSP) / X_S.
        const Result ref = zmpctl({"reference", "--kind", "proposed", "--h", "0.45", "--frame",
                                   "foot", "--duration", "5"});
        QCOMPARE(ref.code, 0);
        QTemporaryDir dir;
        const QString path = writeFile(dir, "reference.csv", ref.out.toUtf8());
        const Result r = zmpctl({"estimate", "--input", path, "--json"});
        QCOMPARE(r.code, 0);
        const double reach = 0.055 * (1 - 2.0 / 20);
        QCOMPARE(r.json().value("steps").toInt(), 5);
        QVERIFY(near(r.json().value("alpha_e").toDouble(), 0.1 * 0.07 / (2 * reach), 1e-3));
        QVERIFY(near(r.json().value("h_e").toDouble(), reach * 0.45 / 0.047, 2e-3));
    }

    void estimateRefusesBadFiles_data() {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("message");
        QTest::newRow("no x_zmp_m") << QByteArray("step,x_m\n1,0.01\n") << "'x_zmp_m'";
        QTest::newRow("bad cell") << QByteArray("step,x_zmp_m\n1,0.01\n1,abc\n")
                                  << "walk.csv:3: x_zmp_m 'abc' is not a finite number";
        QTest::newRow("bad step") << QByteArray("step,x_zmp_m\n1.5,0.01\n")
                                  << "walk.csv:2: step '1.5' is not a whole number";
        QTest::newRow("bad phase")
            << QByteArray("step,x_zmp_m,phase\n1,0.01,swing\n") << "walk.csv:2: phase 'swing'";
        QTest::newRow("double only")
            << QByteArray("step,x_zmp_m,phase\n1,0.01,double\n") << "no single-support samples";
        QTest::newRow("ragged") << QByteArray("step,x_zmp_m\n1,0.01,7\n")
                                << "walk.csv:2: 3 cells where the header has 2";
        QTest::newRow("empty") << QByteArray() << "the file is empty";
    }
    void estimateRefusesBadFiles() {
        QFETCH(QByteArray, content);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const Result r = zmpctl({"estimate", "--input", writeFile(dir, "walk.csv", content)});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }

    void estimateUsageAndFileErrors() {
        QTemporaryDir dir;
        Result r = zmpctl({"estimate", "--input", dir.filePath("missing.csv")});
        QCOMPARE(r.code, 5);
        QVERIFY2(r.err.contains(QStringLiteral("cannot read")), qPrintable(r.err));
        r = zmpctl({"estimate"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--input FILE is required")), qPrintable(r.err));
        const QString good = writeFile(dir, "walk.csv", "step,x_zmp_m\n1,0.01\n1,0.02\n");
        r = zmpctl({"estimate", "--input", good, "--xs", "0"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--xs")), qPrintable(r.err));
    }

    void hlawFitsTable1() {
        // Through (1.8, 0.48) and (2.4, 0.40): slope -0.08/0.6, intercept 0.72, zero at 5.4 s.
        Result r = zmpctl({"hlaw", "--point", "1.8,0.48", "--point", "2.4,0.40"});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.header(),
                 QStringLiteral("slope_per_s,intercept,zero_swing_time_s,residual_rms,points"));
        const auto rows = r.rows();
        QVERIFY(near(cell(rows, 0, 0), -0.08 / 0.6, 1e-9));
        QVERIFY(near(cell(rows, 0, 1), 0.72, 1e-9));
        QVERIFY(near(cell(rows, 0, 2), 5.4, 1e-9));
        QVERIFY(near(cell(rows, 0, 3), 0.0, 1e-12));
        QCOMPARE(rows.at(0).at(4), QStringLiteral("2"));
        r = zmpctl({"hlaw", "--point", "1,0", "--point", "2,1", "--point", "3,0", "--json"});
        QCOMPARE(r.code, 0);
        QVERIFY(near(r.json().value("residual_rms").toDouble(), std::sqrt(2.0 / 9.0), 1e-9));
        QVERIFY(near(r.json().value("slope_per_s").toDouble(), 0.0, 1e-12));
        QVERIFY(near(r.json().value("intercept").toDouble(), 1.0 / 3.0, 1e-12));
        QCOMPARE(r.json().value("points").toInt(), 3);
    }

    void helpExitsZero() {
        for (const char* command : {"reference", "estimate", "hlaw"}) {
            const Result r = zmpctl({QString::fromLatin1(command), "--help"});
            QCOMPARE(r.code, 0);
            QVERIFY(r.out.contains(QStringLiteral("zmpctl %1").arg(QString::fromLatin1(command))));
        }
    }
};

QTEST_GUILESS_MAIN(TestZmpctlReference)
#include "tst_ZmpctlReference.moc"
