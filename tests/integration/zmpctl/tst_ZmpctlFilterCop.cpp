// zmpctl filter and zmpctl cop as scripts use them: CSV through standard input and output, the
// results checked against the analytic filter gain and against statics, bad input refused with
// exit code 2 and a file that cannot be read with 5.
#include "tst_ProgramRun.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace {

using Run = zmp::test::ProgramTextRun;
using zmp::test::zmpctlText;

/// The rows of a CSV output, each split into cells; the header first.
QList<QStringList> table(const QString& csv) {
    QList<QStringList> rows;
    for (const QString& line : csv.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        rows << line.split(QLatin1Char(','));
    }
    return rows;
}

// The paper robot's calibration (resources/robot/paper-robot.json): 12 counts, 0.02 N/count.
constexpr double kOffset = 12;
constexpr double kGain = 0.02;
constexpr double kXs = 0.047;
constexpr double kYs = 0.02;

/// The 4 readings (counts) of a foot carrying `weight` newtons at (x, y) of its sole, shared as a
/// rigid plate on 4 corner sensors shares it. Sensor order: (+x,+y), (+x,−y), (−x,+y), (−x,−y).
QStringList footCounts(double weight, double x, double y) {
    QStringList cells;
    for (const auto& [sx, sy] :
         {std::pair{1, 1}, std::pair{1, -1}, std::pair{-1, 1}, std::pair{-1, -1}}) {
        const double share = (kXs + sx * x) / (2 * kXs) * (kYs + sy * y) / (2 * kYs);
        cells << QString::number(kOffset + weight * share / kGain, 'g', 17);
    }
    return cells;
}

double cell(const QList<QStringList>& t, int row, const QString& column) {
    return t.at(row).at(t.at(0).indexOf(column)).toDouble();
}

} // namespace

class TestZmpctlFilterCop : public QObject {
    Q_OBJECT
private slots:
    void filterPassesDcAndHalvesPowerAtTheCutoff() {
        // A sine at the cutoff leaves with amplitude 1/√2 (−3.01 dB); a constant column and the
        // time column leave unchanged; the header is the input's.
        const double rate = 100;
        const double cutoff = 5;
        QByteArray csv = "t_s,x_zmp_m,level\n";
        const int n = 4000;
        for (int i = 0; i < n; ++i) {
            const double t = i / rate;
            csv += QByteArray::number(t, 'g', 17) + "," +
                   QByteArray::number(std::sin(2 * std::numbers::pi * cutoff * t), 'g', 17) +
                   ",512\n";
        }
        const Run r = zmpctlText({"filter", "--cutoff", "5", "--rate", "100", "--order", "2"}, csv);
        QCOMPARE(r.exitCode, 0);
        const QList<QStringList> t = table(r.out);
        QCOMPARE(t.size(), n + 1);
        QCOMPARE(t.at(0).join(QLatin1Char(',')), QStringLiteral("t_s,x_zmp_m,level"));
        // The amplitude over the last 100 periods (20 samples each), projected on sin and cos.
        double sine = 0;
        double cosine = 0;
        for (int i = n / 2; i < n; ++i) {
            const double phase = 2 * std::numbers::pi * cutoff * i / rate;
            sine += cell(t, i + 1, QStringLiteral("x_zmp_m")) * std::sin(phase);
            cosine += cell(t, i + 1, QStringLiteral("x_zmp_m")) * std::cos(phase);
            QVERIFY(std::abs(cell(t, i + 1, QStringLiteral("level")) - 512) < 1e-9);
        }
        const double amplitude = 2 * std::hypot(sine, cosine) / (n / 2);
        QVERIFY2(std::abs(amplitude - std::sqrt(0.5)) < 1e-6, QByteArray::number(amplitude));
        QCOMPARE(cell(t, 1234, QStringLiteral("t_s")), 1233 / rate);
    }

    void filterRefusesBadInput_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QByteArray>("input");
        QTest::addColumn<QString>("message");
        const QByteArray good = "a\n1\n";
        QTest::newRow("no rate") << QStringList{"filter", "--cutoff", "5"} << good
                                 << "--rate is required";
        QTest::newRow("cutoff above Nyquist")
            << QStringList{"filter", "--cutoff", "60", "--rate", "100"} << good
            << "below half the sample rate";
        QTest::newRow("order 9") << QStringList{"filter", "--cutoff", "5", "--rate",
                                                "100",    "--order",  "9"}
                                 << good << "--order: 9 is out of range [1, 8]";
        QTest::newRow("negative rate")
            << QStringList{"filter", "--cutoff", "5", "--rate", "-100"} << good << "--rate";
        QTest::newRow("not a number") << QStringList{"filter", "--cutoff", "5", "--rate", "100"}
                                      << QByteArray("a,b\n1,2\n3,oops\n")
                                      << "stdin:3: column 'b': 'oops' is not a finite number";
        QTest::newRow("short row")
            << QStringList{"filter", "--cutoff", "5", "--rate", "100"} << QByteArray("a,b\n1\n")
            << "stdin:2: 1 cells where the header has 2";
        QTest::newRow("no header") << QStringList{"filter", "--cutoff", "5", "--rate", "100"}
                                   << QByteArray("") << "no header line";
        QTest::newRow("column twice") << QStringList{"filter", "--cutoff", "5", "--rate", "100"}
                                      << QByteArray("a,a\n1,2\n") << "column 'a' is named twice";
    }

    void filterRefusesBadInput() {
        QFETCH(QStringList, arguments);
        QFETCH(QByteArray, input);
        QFETCH(QString, message);
        const Run r = zmpctlText(arguments, input);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void copFindsTheLoadWhereStaticsPutsIt() {
        // Row 1: 20 N on the left foot at (0.02, 0.005), the right foot in the air.
        // Row 2: 8 N left at (−0.01, 0), 12 N right at (0.03, −0.01), the right foot 0.07 m ahead:
        //        in the right (loaded) foot's frame, x = (8 (−0.01 − 0.07) + 12 · 0.03) / 20.
        // Row 3: nothing on either foot: lifted.
        QByteArray csv = "t_s,l0,l1,l2,l3,r0,r1,r2,r3\n";
        csv += "0," + (footCounts(20, 0.02, 0.005) + footCounts(0, 0, 0)).join(',').toUtf8() + "\n";
        csv += "0.02," +
               (footCounts(8, -0.01, 0) + footCounts(12, 0.03, -0.01)).join(',').toUtf8() + "\n";
        csv += "0.04," + (footCounts(0, 0, 0) + footCounts(0, 0, 0)).join(',').toUtf8() + "\n";
        const Run r = zmpctlText({"cop", "--step", "0.07"}, csv);
        QCOMPARE(r.exitCode, 0);
        const QList<QStringList> t = table(r.out);
        QCOMPARE(t.size(), 4);
        QCOMPARE(t.at(0).join(','),
                 QStringLiteral("t_s,f_left_n,f_right_n,x_cop_left_m,y_cop_left_m,x_cop_right_m,"
                                "y_cop_right_m,x_cop_m,y_cop_m,support_foot,lifted"));
        const auto near = [](double a, double b) {
            return std::abs(a - b) < 1e-9;
        };
        QVERIFY(near(cell(t, 1, "f_left_n"), 20));
        QVERIFY(near(cell(t, 1, "f_right_n"), 0));
        QVERIFY(near(cell(t, 1, "x_cop_left_m"), 0.02));
        QVERIFY(near(cell(t, 1, "y_cop_left_m"), 0.005));
        QVERIFY(near(cell(t, 1, "x_cop_m"), 0.02));
        QCOMPARE(t.at(1).at(9), QStringLiteral("left"));
        QCOMPARE(t.at(1).at(10), QStringLiteral("0"));

        QVERIFY(near(cell(t, 2, "f_right_n"), 12));
        QVERIFY(near(cell(t, 2, "x_cop_right_m"), 0.03));
        QVERIFY(near(cell(t, 2, "y_cop_right_m"), -0.01));
        QVERIFY(near(cell(t, 2, "x_cop_m"), (8 * (-0.01 - 0.07) + 12 * 0.03) / 20));
        // The left foot lies 0.08 m (hip spacing) to the right foot's left.
        QVERIFY(near(cell(t, 2, "y_cop_m"), (8 * (0 + 0.08) + 12 * -0.01) / 20));
        QCOMPARE(t.at(2).at(9), QStringLiteral("right"));

        QCOMPARE(t.at(3).at(10), QStringLiteral("1"));
        QVERIFY(near(cell(t, 3, "x_cop_m"), 0));

        // Asked for the left foot's frame, the same point of row 2 is 0.07 m further ahead.
        const Run left = zmpctlText({"cop", "--step", "0.07", "--support", "left"}, csv);
        QCOMPARE(left.exitCode, 0);
        QVERIFY(near(cell(table(left.out), 2, "x_cop_m"), (8 * -0.01 + 12 * (0.03 + 0.07)) / 20));
    }

    void copUsesTheGivenRobotsCalibration() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QFile shipped(QStringLiteral(ZMP_SOURCE_DIR "/resources/robot/paper-robot.json"));
        QVERIFY(shipped.open(QIODevice::ReadOnly));
        QJsonObject robot = QJsonDocument::fromJson(shipped.readAll()).object();
        QJsonArray sensors = robot.value("sensors").toArray();
        for (qsizetype i = 0; i < sensors.size(); ++i) {
            QJsonObject s = sensors.at(i).toObject();
            s.insert("calibration",
                     QJsonObject{{"offset_counts", 100}, {"gain_n_per_count", 0.05}});
            sensors.replace(i, s);
        }
        robot.insert("sensors", sensors);
        const QString path = dir.filePath("robot.json");
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(robot).toJson());
        out.close();
        // 300 counts on every sensor: 0.05 · (300 − 100) = 10 N each, 40 N a foot.
        const Run r = zmpctlText({"cop", "--robot", path}, "l0,l1,l2,l3,r0,r1,r2,r3\n"
                                                           "300,300,300,300,300,300,300,300\n");
        QCOMPARE(r.exitCode, 0);
        QVERIFY(std::abs(cell(table(r.out), 1, "f_left_n") - 40) < 1e-9);
    }

    void copRefusesBadInput() {
        const QByteArray header = "l0,l1,l2,l3,r0,r1,r2,r3\n";
        Run r = zmpctlText({"cop"}, header + "1024,0,0,0,0,0,0,0\n");
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("stdin:2: l0 = 1024 is outside the 10-bit ADC's range [0, 1023]"),
                 qPrintable(r.err));
        r = zmpctlText({"cop"}, "l0,l1,l2,l3,r0,r1,r2\n0,0,0,0,0,0,0\n");
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("'r3' is missing"), qPrintable(r.err));
        r = zmpctlText({"cop", "--support", "both"}, header);
        QCOMPARE(r.exitCode, 2);

        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        r = zmpctlText({"cop", "--robot", dir.filePath("none.json")}, header);
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("none.json"), qPrintable(r.err));
        const QString bad = dir.filePath("bad.json");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"schema": "zmp-robot-description", "version": 7})");
        f.close();
        r = zmpctlText({"cop", "--robot", bad}, header);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("bad.json: version: version 7 is not supported"),
                 qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestZmpctlFilterCop)
#include "tst_ZmpctlFilterCop.moc"
