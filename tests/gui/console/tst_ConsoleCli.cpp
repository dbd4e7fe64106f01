// zmp-console's command line as scripts use it (docs/cli.md, "zmp-console"): usage errors and
// their exit codes, and --walk N --exit-after-walk on the built-in simulated robot, whose
// summary is checked against the session it recorded (read back with SessionReader).
#include "session/LoopSample.h"
#include "session/SessionReader.h"
#include "tst_GaitFileSamples.h"

#include "tst_ProgramRun.h"
#include "tst_RobotSimProcess.h"

#include "zmp_wire.h"

#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <csignal>

namespace {

using Run = zmp::test::ProgramRun;

/// zmp-console's environment: offscreen, and its own data folder (`dataHome`, or a fresh one),
/// so that no recording lands in the user's sessions.
QProcessEnvironment consoleEnvironment(const QString& dataHome) {
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    e.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    e.insert(QStringLiteral("XDG_DATA_HOME"), dataHome);
    return e;
}

Run console(const QStringList& arguments, int timeout_ms = 20000, QString dataHome = {}) {
    zmp::test::ProgramOptions options;
    options.timeout_ms = timeout_ms;
    QTemporaryDir home;
    options.environment = consoleEnvironment(dataHome.isEmpty() ? home.path() : dataHome);
    return zmp::test::runProgram(QStringLiteral(ZMP_CONSOLE_PATH), arguments, options);
}

// The nearest-rank percentile, written here independently of the console's report.
double nearestRank(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

} // namespace

class TestConsoleCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void usageErrorsExitWithTwo_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("exit without walk")
            << QStringList{"--exit-after-walk"} << QStringLiteral("--exit-after-walk needs --walk");
        QTest::newRow("steps not a number")
            << QStringList{"--walk", "four"} << QStringLiteral("--walk: 'four'");
        QTest::newRow("no steps") << QStringList{"--walk", "0"}
                                  << QStringLiteral("--walk: 0 is out of range");
        QTest::newRow("walk without connection") << QStringList{"--walk", "2", "--no-connect"}
                                                 << QStringLiteral("--walk needs the connection");
        QTest::newRow("record and no-record")
            << QStringList{"--record", "x.db", "--no-record"}
            << QStringLiteral("--record and --no-record exclude each other");
        QTest::newRow("two robots") << QStringList{"--simulate", "--tcp", "localhost:1"}
                                    << QStringLiteral("exclude each other");
    }
    void usageErrorsExitWithTwo() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run r = console(arguments);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void aRecordingThatCannotBeOpenedExitsWithFive() {
        const Run r =
            console({"--record", "/nonexistent-folder/x.db", "--walk", "1", "--exit-after-walk"});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("--record: cannot record into /nonexistent-folder/x.db"),
                 qPrintable(r.err));
    }

    // It aborted (exit 134): the key file's read failure was not caught.
    void anUnreadableKeyFileExitsWithFiveNamingIt() {
        const Run r = console({"--simulate", "--key", "/nonexistent-folder/robot.key"});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("/nonexistent-folder/robot.key"), qPrintable(r.err));
    }

    void anUnusableDataFolderIsSaidAndExitsWithFive() {
        // The data folder's place is taken by a file: the default recording cannot start
        // (whoever runs the test, root included).
        QTemporaryDir dir;
        const QString blocked = dir.filePath("not-a-folder");
        QFile file(blocked);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.close();
        const Run r = console({"--walk", "1", "--exit-after-walk"}, 60000, blocked);
        QCOMPARE(r.exitCode, 5);
        const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(summary["ended"].toString(), QStringLiteral("walked"));
        QCOMPARE(summary["recorded"].toBool(true), false);
        QVERIFY(summary["recording_error"].toString().contains(blocked));
        QVERIFY2(r.err.contains(QStringLiteral("not recorded")), qPrintable(r.err));
    }

    void aFallWhileStandingUpEndsTheWalkAndTheConsole() {
        // The robot a zmp-robot-sim process, pushed over 1 s into its time: before the walk
        // began (or before the console even connected), either way the walk ends as a fall.
        zmp::test::RobotSimProcess robot(QStringLiteral(ZMP_ROBOT_SIM_PATH), {"--push", "5@1"});
        const QString pty = robot.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), robot.err.constData());
        const Run r =
            console({"--port", pty, "--walk", "4", "--exit-after-walk", "--no-record"}, 60000);
        QCOMPARE(r.exitCode, 3);
        const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(summary["ended"].toString(), QStringLiteral("fell"));
        QCOMPARE(summary["steps_done"].toInt(), 0);
    }

    void sigtermHoldsTheRobotAndSaysInterrupted_data() {
        QTest::addColumn<bool>("exitAfterWalk");
        QTest::newRow("--exit-after-walk") << true;
        QTest::newRow("window only") << false;
    }
    void sigtermHoldsTheRobotAndSaysInterrupted() {
        QFETCH(bool, exitAfterWalk);
        QTemporaryDir dir;
        const QString db = dir.filePath("walk.db");
        QStringList arguments{"--walk", "10000", "--record", db};
        if (exitAfterWalk)
            arguments << "--exit-after-walk";
        QProcess p;
        p.setProcessEnvironment(consoleEnvironment(dir.path()));
        p.start(QStringLiteral(ZMP_CONSOLE_PATH), arguments);
        QVERIFY(p.waitForStarted());
        // Recording, so standing or walking (polled: whatever the machine's speed).
        QElapsedTimer timer;
        timer.start();
        while (QFileInfo(db + QStringLiteral("-wal")).size() < 256 * 1024 &&
               timer.elapsed() < 30000 && p.state() == QProcess::Running) {
            p.waitForFinished(50);
        }
        QVERIFY(p.state() == QProcess::Running);
        ::kill(static_cast<pid_t>(p.processId()), SIGTERM);
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        if (exitAfterWalk) {
            const QJsonObject summary = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
            QCOMPARE(summary["ended"].toString(), QStringLiteral("interrupted"));
            QCOMPARE(summary["recorded"].toBool(), true);
        }
        zmp::session::SessionReader reader(db.toStdString()); // closed properly: it opens
        const auto samples = reader.samples();
        QVERIFY(!samples.empty());
        QVERIFY(samples.back().robotStatus & ZMP_STATUS_HOLD_ACTIVE); // left holding
        bool said = false;
        for (const auto& e : reader.events())
            said = said || QString::fromStdString(e.text).contains("interrupted: SIGTERM");
        QVERIFY(said);
    }

    void aMalformedGaitFileExitsWithTwoNamingItsLine() {
        QTemporaryDir dir;
        const QString path = zmp::test::malformedGaitFile(dir);
        const Run r = console({"--gait-file", path, "--walk", "1", "--exit-after-walk"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(
            r.err.contains("--gait-file: " + path + ":3, column 'ankle_left_deg': not a number"),
            qPrintable(r.err));
        QVERIFY(r.out.isEmpty()); // no walk, no summary
    }

    void anUnreadableGaitFileExitsWithFive() {
        const Run r = console({"--gait-file", "/nonexistent-folder/gait.csv", "--no-connect"});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("/nonexistent-folder/gait.csv"), qPrintable(r.err));
    }

    void walksTheGaitFromFileAndRecordsWhichGait() {
        QTemporaryDir dir;
        const QString db = dir.filePath("gait.db");
        const Run r = console({"--gait-file", zmp::test::kGaitSample, "--walk", "1",
                               "--exit-after-walk", "--record", db},
                              60000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(summary["ended"].toString(), QStringLiteral("walked"));
        QCOMPARE(summary["steps_done"].toInt(), 1);
        QCOMPARE(summary["gait"].toString(), zmp::test::kGaitSample);

        // The recording names the file and its content: the SHA-256 computed here, not by the
        // console, and the event comes before the walk.
        QFile sample(zmp::test::kGaitSample);
        QVERIFY(sample.open(QIODevice::ReadOnly));
        const QString sha = QString::fromLatin1(
            QCryptographicHash::hash(sample.readAll(), QCryptographicHash::Sha256).toHex());
        zmp::session::SessionReader reader(db.toStdString());
        const auto events = reader.events();
        const auto named = std::find_if(events.begin(), events.end(), [&](const auto& e) {
            const QString text = QString::fromStdString(e.text);
            return text.startsWith(QStringLiteral("gait: recorded, from ") +
                                   zmp::test::kGaitSample) &&
                   text.contains(sha);
        });
        QVERIFY2(named != events.end(), "no event names the gait file and its SHA-256");
        const auto walking = std::find_if(events.begin(), events.end(), [](const auto& e) {
            return QString::fromStdString(e.text).contains(QStringLiteral("-> walking"));
        });
        QVERIFY(walking != events.end());
        QVERIFY(named < walking);
    }

    void walksThenReportsWhatItRecorded() {
        QTemporaryDir dir;
        const QString db = dir.filePath("walk.db");
        const Run r = console({"--walk", "1", "--exit-after-walk", "--record", db}, 60000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QJsonParseError error{};
        const QJsonObject summary = QJsonDocument::fromJson(r.out, &error).object();
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(summary["ended"].toString(), QStringLiteral("walked"));
        QCOMPARE(summary["steps_done"].toInt(), 1);
        QCOMPARE(summary["recorded"].toBool(), true);
        QCOMPARE(summary["recording"].toString(), db);
        QCOMPARE(summary["link"].toObject()["losses"].toInt(), 0);

        // The recording, read back: one row per loop period, none missing, and the summary's
        // latency taken over exactly its walking samples.
        zmp::session::SessionReader reader(db.toStdString());
        const auto samples = reader.samples();
        QVERIFY(!samples.empty());
        QCOMPARE(samples.back().period - samples.front().period + 1, samples.size());
        std::vector<double> walking;
        for (const auto& s : samples) {
            if (s.state == zmp::session::LoopState::Walking ||
                s.state == zmp::session::LoopState::Stopping) {
                walking.push_back(s.latency_s);
            }
        }
        const QJsonObject latency = summary["latency_us"].toObject();
        QCOMPARE(summary["gui_ring_drops"].toInteger(), 0);
        QCOMPARE(latency["samples"].toInteger(), static_cast<qint64>(walking.size()));
        QCOMPARE(latency["p50"].toDouble(), nearestRank(walking, 0.5) * 1e6);
        QCOMPARE(latency["p99"].toDouble(), nearestRank(walking, 0.99) * 1e6);
        QCOMPARE(latency["max"].toDouble(), nearestRank(walking, 1.0) * 1e6);
    }
};

QTEST_GUILESS_MAIN(TestConsoleCli)
#include "tst_ConsoleCli.moc"
