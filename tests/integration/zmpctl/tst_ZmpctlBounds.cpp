// Inputs without bounds and untrusted bytes (issue 12): /dev/zero as a file or on standard
// input is refused (exit 2 naming it), not read until the memory runs out; a 200,000-column
// header is read in linear time; 1e400 in a robot description is bad input naming its line,
// not an internal error; a sidecar's scale= names a file beside the model, never /etc/passwd;
// control bytes of a file are escaped in messages; hlaw refuses ill-conditioned points and
// fits a flat line exactly. Oracles: the bounds and messages of docs/cli.md; the bytes of the
// messages (no ESC); arithmetic done here.
#include "tst_ProgramRun.h"
#include "tst_TestFiles.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

/// Runs a program with standard input from `inputFile` (or `input`'s bytes).
Run run(const QString& program, const QStringList& arguments, const QString& inputFile = {},
        const QByteArray& input = {},
        const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    if (!inputFile.isEmpty()) {
        p.setStandardInputFile(inputFile);
    }
    p.start(program, arguments);
    if (!p.waitForStarted(20000)) {
        return {};
    }
    if (inputFile.isEmpty()) {
        p.write(input);
        p.closeWriteChannel();
    }
    Run r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        r.err = "timed out";
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

Run zmpctl(const QStringList& arguments, const QString& inputFile = {},
           const QByteArray& input = {}) {
    return run(QStringLiteral(ZMPCTL_PATH), arguments, inputFile, input);
}

const QString kModel = QStringLiteral(ZMP_SOURCE_DIR "/resources/control/default-svr.model");
const QString kRobot = QStringLiteral(ZMP_SOURCE_DIR "/resources/robot/paper-robot.json");

} // namespace

class TestZmpctlBounds : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void anEndlessInputIsRefused_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<bool>("onStdin");
        QTest::newRow("estimate --input")
            << QStringList{"estimate", "--input", "/dev/zero"} << false;
        QTest::newRow("cop --robot") << QStringList{"cop", "--robot", "/dev/zero"} << false;
        QTest::newRow("svr info --model")
            << QStringList{"svr", "info", "--model", "/dev/zero"} << false;
        QTest::newRow("svr predict stdin")
            << QStringList{"svr", "predict", "--model", kModel} << true;
        QTest::newRow("filter stdin")
            << QStringList{"filter", "--cutoff", "5", "--rate", "100"} << true;
        QTest::newRow("cop stdin") << QStringList{"cop"} << true;
    }
    void anEndlessInputIsRefused() {
        QFETCH(QStringList, arguments);
        QFETCH(bool, onStdin);
        const Run r = zmpctl(arguments, onStdin ? QStringLiteral("/dev/zero") : QString());
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("MiB"), r.err.constData());
        if (!onStdin) {
            QVERIFY2(r.err.contains("/dev/zero"), r.err.constData());
        }
    }

    void theConsoleRefusesAnEndlessGaitFile() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("XDG_DATA_HOME"), dir_.path());
        const Run r = run(QStringLiteral(ZMP_CONSOLE_PATH),
                          {"--gait-file", "/dev/zero", "--no-connect", "--no-record"}, {}, {}, env);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("/dev/zero") && r.err.contains("MiB"), r.err.constData());
    }

    void aWideHeaderIsReadInLinearTime() {
        // 400,000 columns, the last named like the first: the duplicate is found by a hash, in
        // a second, not by 8e10 comparisons (200,000 columns took 58 s before the fix on this
        // machine; the run's limit here is 60 s).
        QByteArray header;
        for (int i = 0; i < 400000; ++i) {
            header += "c" + QByteArray::number(i) + ",";
        }
        header += "c0\n";
        const Run r = zmpctl({"filter", "--cutoff", "5", "--rate", "100"}, {}, header);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("column 'c0' is named twice"), r.err.left(300).constData());
    }

    void aNumberBeyondADoubleIsBadInputNamingItsLine() {
        QByteArray json = zmp::test::readTestFile(kRobot);
        QVERIFY(!json.isEmpty());
        // The first mass in the file becomes 1e400.
        const QRegularExpression mass(QStringLiteral("(\"mass_kg\"\\s*:\\s*)[-0-9.eE+]+"));
        const QString text = QString::fromUtf8(json);
        const auto m = mass.match(text);
        QVERIFY(m.hasMatch());
        const int line =
            static_cast<int>(text.left(m.capturedStart()).count(QLatin1Char('\n'))) + 1;
        QString changed = text;
        changed.replace(m.capturedStart(), m.capturedLength(), m.captured(1) + "1e400");
        const QString path =
            zmp::test::writeTestFile(dir_, QStringLiteral("huge.json"), changed.toUtf8());
        const Run r = zmpctl({"cop", "--robot", path}, {}, "l0,l1,l2,l3,r0,r1,r2,r3\n");
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(!r.err.contains("internal error"), r.err.constData());
        QVERIFY2(r.err.contains("1e400") &&
                     r.err.contains(QByteArray("line ") + QByteArray::number(line)),
                 r.err.constData());
    }

    void aSidecarNamesAScaleBesideTheModelOnly_data() {
        QTest::addColumn<QString>("scale");
        QTest::newRow("absolute") << "/etc/passwd";
        QTest::newRow("up the tree") << "../../../../../../etc/passwd";
        QTest::newRow("into a folder") << "sub/x.scale";
    }
    void aSidecarNamesAScaleBesideTheModelOnly() {
        QFETCH(QString, scale);
        QTemporaryDir dir;
        const QString model = dir.filePath(QStringLiteral("m.model"));
        QVERIFY(QFile::copy(kModel, model));
        QByteArray meta = zmp::test::readTestFile(kModel + ".meta");
        meta.replace("\nscale=default-svr.model.scale", "\nscale=" + scale.toUtf8());
        QVERIFY(meta.contains("\nscale=" + scale.toUtf8()));
        zmp::test::writeTestFile(dir, QStringLiteral("m.model.meta"), meta);
        const Run r = zmpctl({"svr", "info", "--model", model});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("must name a file in the model's folder"), r.err.constData());
        QVERIFY(!r.out.contains("root"));
    }

    void controlBytesOfAFileAreEscaped() {
        // An ESC sequence in a column name and in a cell: the message quotes them as \x1b.
        const Run r = zmpctl({"filter", "--cutoff", "5", "--rate", "100"}, {},
                             "t_s,a\x1b[2J\n0,\x1b]0;owned\x07\n");
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(!r.err.contains('\x1b') && !r.err.contains('\x07'), r.err.toHex().constData());
        QVERIFY2(r.err.contains("\\x1b"), r.err.constData());

        const QString gait =
            zmp::test::writeTestFile(dir_, QStringLiteral("gait.csv"),
                                     "phase,hip_left_deg\x1b[2J,knee_left_deg\n0,x\x1b[5m,1\n");
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("XDG_DATA_HOME"), dir_.path());
        const Run c = run(QStringLiteral(ZMP_CONSOLE_PATH),
                          {"--gait-file", gait, "--no-connect", "--no-record"}, {}, {}, env);
        QCOMPARE(c.exitCode, 2);
        QVERIFY2(!c.err.contains('\x1b'), c.err.toHex().constData());

        const Run u = zmpctl({"no\x1b[2Jsuch"});
        QCOMPARE(u.exitCode, 2);
        QVERIFY2(!u.err.contains('\x1b'), u.err.toHex().constData());
    }

    void anErrorQuotesABoundedPartOfItsInput() {
        // A header of 1 MB that is not a CSV header, and a 1 MB cell: the refusal quotes the
        // start of each, not all of it (it printed 8 MB of "\x00" before).
        const QString header = zmp::test::writeTestFile(dir_, QStringLiteral("zeros.csv"),
                                                        QByteArray(1'000'000, '\0'));
        const Run h = zmpctl({"estimate", "--input", header});
        QCOMPARE(h.exitCode, 2);
        QVERIFY2(h.err.size() < 2000, qPrintable(QString::number(h.err.size())));
        const QString cell =
            zmp::test::writeTestFile(dir_, QStringLiteral("cell.csv"),
                                     "step,x_zmp_m\n1," + QByteArray(1'000'000, 'a') + "\n");
        const Run c = zmpctl({"estimate", "--input", cell});
        QCOMPARE(c.exitCode, 2);
        QVERIFY2(c.err.size() < 2000, qPrintable(QString::number(c.err.size())));
        QVERIFY2(c.err.contains("..."), c.err.constData());
    }

    void hlawRefusesPointsTooCloseForALine() {
        const Run r = zmpctl({"hlaw", "--point", "2,0.4", "--point", "2.0000000001,0.5"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("ill-conditioned"), r.err.constData());
    }

    void hlawFitsAFlatLineExactly_data() {
        QTest::addColumn<QStringList>("points");
        QTest::newRow("three") << QStringList{"1.8,0.4", "2.4,0.4", "3,0.4"}; // was -2.6e-17
        QTest::newRow("three more") << QStringList{"1.7,0.3", "2.3,0.3", "2.9,0.3"};
        QTest::newRow("two") << QStringList{"1.8,0.7", "2.1,0.7"};
        QTest::newRow("five") << QStringList{"1.55,0.41", "1.9,0.41", "2.35,0.41", "2.6,0.41",
                                             "3.1,0.41"};
    }
    void hlawFitsAFlatLineExactly() {
        QFETCH(QStringList, points);
        QStringList arguments{"hlaw", "--json"};
        for (const QString& p : points) {
            arguments << "--point" << p;
        }
        const Run r = zmpctl(arguments);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        // Exactly (QCOMPARE on doubles is fuzzy: -2.6e-17 would pass it).
        QVERIFY2(o.value("slope_per_s").toDouble() == 0.0, r.out.constData());
        QVERIFY2(o.value("zero_swing_time_s").isNull(), r.out.constData()); // not 1.5e16 s
        QCOMPARE(o.value("intercept").toDouble(), points.first().section(',', 1).toDouble());
        QCOMPARE(o.value("residual_rms").toDouble(), 0.0);
    }
};

QTEST_GUILESS_MAIN(TestZmpctlBounds)
#include "tst_ZmpctlBounds.moc"
