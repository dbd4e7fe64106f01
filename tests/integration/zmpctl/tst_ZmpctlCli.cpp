// zmpctl's contract with scripts: its version, its help, and its exit codes on usage errors.
#include "core/Version.h"

#include "tst_ProgramRun.h"

#include <QtTest>

namespace {

using Run = zmp::test::ProgramTextRun;
using zmp::test::zmpctlText;

} // namespace

class TestZmpctlCli : public QObject {
    Q_OBJECT
private slots:
    void versionPrintsTheProjectVersion() {
        const Run r = zmpctlText({"--version"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.trimmed(), QStringLiteral("zmpctl %1").arg(zmp::kVersion));
    }

    void helpListsTheCommands() {
        const Run r = zmpctlText({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains(QStringLiteral("Usage: zmpctl")));
        QVERIFY(r.out.contains(QStringLiteral("info")));
    }

    void noArgumentsIsAUsageError() {
        const Run r = zmpctlText({});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("Usage: zmpctl")));
    }

    void unknownCommandIsAUsageError() {
        const Run r = zmpctlText({"frobnicate"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("unknown command 'frobnicate'")), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }

    void unknownOptionIsAUsageError() {
        const Run r = zmpctlText({"info", "--no-such-option"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("no-such-option")), qPrintable(r.err));
    }

    void strayArgumentIsAUsageError() {
        const Run r = zmpctlText({"info", "extra"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("unexpected argument 'extra'")), qPrintable(r.err));
    }

    void infoJsonNamesTheVersion() {
        const Run r = zmpctlText({"info", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o.value(QStringLiteral("zmp")).toString(), QString::fromUtf8(zmp::kVersion));
        QVERIFY(o.value(QStringLiteral("mujoco")).toString().startsWith(QStringLiteral("2.")));
    }

    void walkNeedsExactlyOneRobot() {
        Run r = zmpctlText({"walk"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--simulate")), qPrintable(r.err));
        r = zmpctlText({"walk", "--simulate", "--tcp", "localhost:1"});
        QCOMPARE(r.exitCode, 2);
        r = zmpctlText({"walk", "--simulate", "--step-length", "0.5"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("step-length")), qPrintable(r.err));
        r = zmpctlText({"walk", "--port", "/dev/null", "--push", "1"});
        QCOMPARE(r.exitCode, 2); // disturbances are the simulator's
    }

    void walkWithNoRobotIsALinkLoss() {
        const Run r = zmpctlText(
            {"walk", "--port", "/nonexistent/tty", "--connect-timeout", "0.5", "--json"});
        QCOMPARE(r.exitCode, 4);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o.value(QStringLiteral("ended")).toString(), QStringLiteral("no_robot"));
        QCOMPARE(o.value(QStringLiteral("steps_done")).toInt(), 0);
    }

    void walkOnTheSimulatorReportsItsSummary() {
        const Run r = zmpctlText({"walk", "--simulate", "--steps", "2", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o.value(QStringLiteral("ended")).toString(), QStringLiteral("walked"));
        QCOMPARE(o.value(QStringLiteral("steps_done")).toInt(), 2);
        QCOMPARE(o.value(QStringLiteral("per_step")).toArray().size(), 2);
        for (const char* key : {"xn_rms", "nm_rms", "link", "latency_us"}) {
            QVERIFY2(o.contains(QLatin1String(key)), key);
        }
        QCOMPARE(
            o.value(QStringLiteral("link")).toObject().value(QStringLiteral("crc_errors")).toInt(),
            0);
    }

    void subcommandHelpExitsZero() {
        const Run r = zmpctlText({"info", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains(QStringLiteral("zmpctl info")));
    }
};

QTEST_MAIN(TestZmpctlCli)
#include "tst_ZmpctlCli.moc"
