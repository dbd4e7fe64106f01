// The one command-line layer of zmpctl, zmp-console and zmp-robot-sim (app/common/CliOptions.h,
// issue 12): an option given twice or a contradictory pair is refused the same way by all
// three (exit 2, the message names the options), repeatable options stay repeatable, and
// zmp-console answers --help, --version and a usage error with no display at all, and without
// one to open says so and exits 10.
// Oracle: docs/cli.md's words for the refusals.
#include "tst_ProgramRun.h"

#include <QTemporaryDir>
#include <QtTest>

namespace {

const QString kZmpctl = QStringLiteral(ZMPCTL_PATH);
const QString kConsole = QStringLiteral(ZMP_CONSOLE_PATH);
const QString kRobotSim = QStringLiteral(ZMP_ROBOT_SIM_PATH);

/// No display of any kind: the platform the console would need cannot start.
QProcessEnvironment noDisplay() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
    return env;
}

zmp::test::ProgramTextRun runIt(const QString& program, const QStringList& arguments) {
    zmp::test::ProgramOptions options;
    options.environment = noDisplay();
    return zmp::test::asText(zmp::test::runProgram(program, arguments, options));
}

} // namespace

class TestCliOptions : public QObject {
    Q_OBJECT
private slots:
    void refusedAlikeByAllThree_data() {
        QTest::addColumn<QString>("program");
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("zmpctl: a number twice")
            << kZmpctl << QStringList{"reference", "--kind", "kurt", "--dsp", "20", "--dsp", "30"}
            << "--dsp given more than once ('20', then '30')";
        QTest::newRow("zmpctl walk: --steps twice")
            << kZmpctl << QStringList{"walk", "--simulate", "--steps", "2", "--steps", "3"}
            << "--steps given more than once ('2', then '3')";
        QTest::newRow("zmpctl: a flag twice")
            << kZmpctl
            << QStringList{"hlaw", "--point", "1.8,0.48", "--point", "2.4,0.4", "--json", "--json"}
            << "--json given more than once";
        QTest::newRow("zmpctl: --h with --h-slope")
            << kZmpctl
            << QStringList{"reference", "--kind", "proposed", "--h", "0.4", "--h-slope", "-0.1"}
            << "--h and --h-slope exclude each other";
        QTest::newRow("zmpctl walk: --h with --h-intercept")
            << kZmpctl << QStringList{"walk", "--simulate", "--h=0.4", "--h-intercept", "0.6"}
            << "--h and --h-intercept exclude each other";
        QTest::newRow("zmpctl walk: --port with --tcp")
            << kZmpctl << QStringList{"walk", "--port", "/dev/null", "--tcp", "localhost:1"}
            << "--port and --tcp exclude each other";
        QTest::newRow("console: --walk twice")
            << kConsole << QStringList{"--walk", "2", "--walk", "3"}
            << "--walk given more than once ('2', then '3')";
        QTest::newRow("console: --port with --tcp")
            << kConsole << QStringList{"--port", "/dev/null", "--tcp", "localhost:1"}
            << "--port and --tcp exclude each other";
        QTest::newRow("console: --baud without --port")
            << kConsole << QStringList{"--baud", "9600"} << "--baud goes with --port";
        QTest::newRow("zmpctl walk: --baud without --port")
            << kZmpctl << QStringList{"walk", "--simulate", "--baud", "9600"}
            << "--baud goes with --port";
        QTest::newRow("zmpctl walk: --h with --h-mode law")
            << kZmpctl << QStringList{"walk", "--simulate", "--h", "0.5", "--h-mode", "law"}
            << "--h sets a constant H and --h-mode law asks for the H law";
        QTest::newRow("zmpctl walk: --h-slope with --h-mode constant")
            << kZmpctl
            << QStringList{"walk", "--simulate", "--h-slope", "-0.1", "--h-mode", "constant"}
            << "--h-slope sets the H law and --h-mode constant does not use it";
        QTest::newRow("zmpctl walk: --h-intercept with --h-mode constant")
            << kZmpctl
            << QStringList{"walk", "--simulate", "--h-intercept", "0.7", "--h-mode", "constant"}
            << "--h-intercept sets the H law and --h-mode constant does not use it";
        QTest::newRow("robot-sim: --seed twice")
            << kRobotSim << QStringList{"--seed", "1", "--seed", "2"}
            << "--seed given more than once ('1', then '2')";
        QTest::newRow("robot-sim: --tcp with --link")
            << kRobotSim << QStringList{"--tcp", "0", "--link", "/tmp/x"}
            << "--tcp and --link exclude each other";
    }
    void refusedAlikeByAllThree() {
        QFETCH(QString, program);
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const auto r = runIt(program, arguments);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void repeatableOptionsStayRepeatable() {
        QTemporaryDir dir;
        const auto sim =
            runIt(kRobotSim, {"--push", "1@1", "--push", "2@2", "--drop", "50@1", "--drop", "50@2",
                              "--write-mjcf", dir.filePath("m.xml")});
        QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
        const auto hlaw = runIt(
            kZmpctl, {"hlaw", "--point", "1.8,0.48", "--point", "2.4,0.4", "--point", "3,0.32"});
        QVERIFY2(hlaw.exitCode == 0, qPrintable(hlaw.err));
    }

    void theConsoleNeedsNoDisplayForHelpVersionOrAUsageError() {
        const auto help = runIt(kConsole, {"--help"});
        QVERIFY2(help.exitCode == 0, qPrintable(help.err));
        QVERIFY(help.out.contains("Usage: zmp-console"));
        QVERIFY(help.out.contains("--gait-file"));
        const auto version = runIt(kConsole, {"--version"});
        QVERIFY2(version.exitCode == 0, qPrintable(version.err));
        QVERIFY(version.out.startsWith("zmp-console "));
        const auto bad = runIt(kConsole, {"--bogus"});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("bogus"), qPrintable(bad.err));
    }

    // Started with no display to open, the console says so and exits 10 (docs/cli.md), not
    // with Qt's abort (134 and a core dump), before anything is connected.
    void theConsoleWithoutADisplaySaysSoAndExits10_data() {
        QTest::addColumn<QString>("display"); // "" unset
        QTest::newRow("no DISPLAY") << QString();
        QTest::newRow("DISPLAY naming no server") << QStringLiteral(":987");
    }

    void theConsoleWithoutADisplaySaysSoAndExits10() {
        QFETCH(QString, display);
        zmp::test::ProgramOptions options;
        options.environment = noDisplay();
        if (!display.isEmpty()) {
            options.environment.insert(QStringLiteral("DISPLAY"), display);
        }
        const auto run = zmp::test::asText(zmp::test::runProgram(kConsole, {}, options));
        QVERIFY2(run.exitCode == 10, qPrintable(QString::number(run.exitCode) + ": " + run.err));
        QVERIFY2(run.err.contains("no display could be opened") &&
                     run.err.contains("QT_QPA_PLATFORM=offscreen"),
                 qPrintable(run.err));
    }

    void helpNamesTheProgramOrTheSubcommand() {
        const auto sim = runIt(kRobotSim, {"--help"});
        QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
        QVERIFY2(sim.out.startsWith("Usage: zmp-robot-sim"), qPrintable(sim.out.left(80)));
        const auto ref = runIt(kZmpctl, {"reference", "--help"});
        QVERIFY2(ref.out.startsWith("Usage: zmpctl reference"), qPrintable(ref.out.left(80)));
    }
};

QTEST_GUILESS_MAIN(TestCliOptions)
#include "tst_CliOptions.moc"
