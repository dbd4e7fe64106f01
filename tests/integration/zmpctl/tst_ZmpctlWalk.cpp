// zmpctl walk as a script runs it, on the real simulator (issue 12): a fall or a loss while
// standing up ends the walk with its own outcome and exit code; the robot's own hold after a
// console stall (the zmpctl process stopped with SIGSTOP, the robot a separate zmp-robot-sim
// process) ends it as robot_held; SIGTERM holds the robot, closes the recording and exits as
// interrupted. Oracles: docs/cli.md's table of outcomes, the recording read back, the robot's
// own account of what it did (its standard error).
#include "session/SessionReader.h"
#include "zmp_wire.h"

#include "tst_Patience.h"
#include "tst_ProgramRun.h"
#include "tst_RobotSimProcess.h"
#include "tst_SessionCsv.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

namespace {

using Run = zmp::test::ProgramRun;
using zmp::test::zmpctl;

QJsonObject summaryOf(const QByteArray& out) {
    return QJsonDocument::fromJson(out).object();
}

/// Waits until the recording's write-ahead log has grown by this many bytes past what opening
/// it wrote: the loop is recording samples, i.e. it stands or walks (polled, whatever the
/// machine's speed).
bool recordingGrew(const QString& db, qint64 bytes, QProcess& process) {
    QElapsedTimer timer;
    timer.start();
    qint64 first = 0;
    while (timer.elapsed() < 30000 && process.state() == QProcess::Running) {
        const qint64 size = QFileInfo(db + QStringLiteral("-wal")).size();
        if (first == 0)
            first = size;
        else if (size >= first + bytes)
            return true;
        process.waitForFinished(50);
    }
    return false;
}

} // namespace

class TestZmpctlWalk : public QObject {
    Q_OBJECT
private slots:
    void aFallOrALossWhileStandingUpEndsTheWalk_data() {
        QTest::addColumn<QStringList>("disturbance");
        QTest::addColumn<QString>("ended");
        QTest::addColumn<int>("code");
        QTest::newRow("push 5@1") << QStringList{"--push", "5@1"} << "fell" << 3;
        QTest::newRow("slope 44") << QStringList{"--slope", "44"} << "fell" << 3;
        QTest::newRow("drop-link 1000@1")
            << QStringList{"--drop-link", "1000@1"} << "link_lost" << 4;
    }
    void aFallOrALossWhileStandingUpEndsTheWalk() {
        QFETCH(QStringList, disturbance);
        QFETCH(QString, ended);
        QFETCH(int, code);
        const Run r =
            zmpctl(QStringList{"walk", "--simulate", "--steps", "4", "--timeout", "30", "--json"} +
                   disturbance);
        const QJsonObject summary = summaryOf(r.out);
        QCOMPARE(summary["ended"].toString(), ended);
        QCOMPARE(r.exitCode, code);
        QCOMPARE(summary["steps_done"].toInt(), 0);
        QVERIFY(!summary["reason"].toString().isEmpty());
    }

    // The same command line, the same walk, to the bit: a lock-step walk stands at the
    // connection's first robot period and lets go in the period it ends, so neither the time
    // this process takes to hear of the connection nor the machine's load shows in what the
    // robot did (two runs differed from the third sample on, and in length). Only the console's
    // wall clock (t_s, arrival_ns, latency_s) and the robot's frame counter differ.
    void twoLockStepWalksRecordTheSameSamples() {
        QTemporaryDir dir;
        QByteArray csv[2];
        double xn[2] = {0, 0};
        for (int i = 0; i < 2; ++i) {
            const QString db = dir.filePath(QStringLiteral("walk%1.db").arg(i));
            const Run r = zmpctl({"walk", "--simulate", "--steps", "1", "--controller", "pd",
                                  "--record", db, "--json"});
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            xn[i] = summaryOf(r.out)["xn_rms"].toDouble();
            csv[i] = zmp::test::robotSide(
                zmp::test::exportSession(QStringLiteral(ZMPCTL_PATH), db, dir.path()));
        }
        QVERIFY(csv[0].count('\n') > 100);
        QCOMPARE(xn[0], xn[1]);
        QCOMPARE(csv[0], csv[1]);
        // The recording ends with the robot reporting its hold, the link closed right after.
        const QList<QByteArray> rows = csv[0].trimmed().split('\n');
        const QList<QByteArray> header = rows.front().split(',');
        const QList<QByteArray> last = rows.back().split(',');
        const auto status = last.at(header.indexOf("robot_status")).toUInt();
        QVERIFY2(status & ZMP_STATUS_HOLD_ACTIVE, rows.back().constData());
    }

    void sigtermHoldsTheRobotClosesTheRecordingAndSaysInterrupted() {
        QTemporaryDir dir;
        const QString db = dir.filePath("walk.db");
        QProcess p;
        p.start(QStringLiteral(ZMPCTL_PATH),
                {"walk", "--simulate", "--steps", "10000", "--record", db, "--json"});
        QVERIFY(p.waitForStarted());
        QVERIFY(recordingGrew(db, 256 * 1024, p));
        ::kill(static_cast<pid_t>(p.processId()), SIGTERM);
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        const QJsonObject summary = summaryOf(p.readAllStandardOutput());
        QCOMPARE(summary["ended"].toString(), QStringLiteral("interrupted"));
        QVERIFY(summary["reason"].toString().contains(QStringLiteral("SIGTERM")));
        QCOMPARE(summary["recorded"].toBool(), true);

        // The recording is whole (it opens: closed properly), says why it ended, and its last
        // sample shows the robot holding: the HOLD reached it before the console let go.
        zmp::session::SessionReader reader(db.toStdString());
        const auto samples = reader.samples();
        QVERIFY(!samples.empty());
        QVERIFY(samples.back().robotStatus & ZMP_STATUS_HOLD_ACTIVE);
        bool said = false;
        for (const auto& e : reader.events())
            said = said || QString::fromStdString(e.text).contains("interrupted: SIGTERM");
        QVERIFY(said);
    }

    void theRobotsOwnHoldAfterAConsoleStallEndsTheWalk() {
        zmp::test::RobotSimProcess robot(QStringLiteral(ZMP_ROBOT_SIM_PATH), {});
        const QString pty = robot.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), robot.err.constData());
        QTemporaryDir dir;
        const QString db = dir.filePath("walk.db");
        QProcess walk;
        walk.start(QStringLiteral(ZMPCTL_PATH), {"walk", "--port", pty, "--steps", "4", "--timeout",
                                                 "60", "--record", db, "--json"});
        QVERIFY(walk.waitForStarted());
        QVERIFY2(robot.waitForError(QStringLiteral("console hello")), robot.err.constData());
        // Recording for a while: the console commands (standing, or walking) when it stalls.
        QVERIFY2(
            recordingGrew(db, 128 * 1024, walk),
            (robot.err + "\nzmpctl: " + walk.readAllStandardOutput() + walk.readAllStandardError())
                .constData());
        // The console stalls (stopped) until the robot's watchdog has engaged its hold.
        ::kill(static_cast<pid_t>(walk.processId()), SIGSTOP);
        const bool held = robot.waitForError(QStringLiteral("command timeout"));
        ::kill(static_cast<pid_t>(walk.processId()), SIGCONT);
        QVERIFY(walk.waitForFinished(zmp::test::kPatienceMs));
        const QByteArray out = walk.readAllStandardOutput();
        // Without the robot's hold, what the console said of its walk tells why.
        QVERIFY2(held, (robot.err + "\nzmpctl: " + out + walk.readAllStandardError()).constData());
        const QJsonObject summary = summaryOf(out);
        QVERIFY2(summary["ended"].toString() == QStringLiteral("robot_held"), out.constData());
        QCOMPARE(walk.exitCode(), 6);
    }
};

QTEST_GUILESS_MAIN(TestZmpctlWalk)
#include "tst_ZmpctlWalk.moc"
