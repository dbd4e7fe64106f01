// zmpctl's messages name what went wrong and where (tester's findings 13, 14): a serial device
// that does not exist, an option given without its value, a negative TIME, a folder given as a
// recording, and a full disk under an export or a recording. The full disk is a file-size limit
// (RLIMIT_FSIZE, SIGXFSZ ignored) set in the child alone: writes past it fail with EFBIG, as
// they fail with ENOSPC on a full file system, without mounting anything.
#include "tst_ProgramRun.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace {

using zmp::test::ProgramRun;
using zmp::test::zmpctl;

/// zmpctl with files limited to `bytes` bytes.
ProgramRun zmpctlWithFilesUpTo(const QStringList& arguments, rlim_t bytes) {
    zmp::test::ProgramOptions options;
    options.timeout_ms = 600000;
    options.inChild = [bytes] {
        ::signal(SIGXFSZ, SIG_IGN); // a write past the limit fails (EFBIG) instead of killing
        const rlimit limit{bytes, bytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    };
    return zmp::test::runProgram(QStringLiteral(ZMPCTL_PATH), arguments, options);
}

/// A short recorded walk on the simulated robot, to annotate and export.
QString recordedWalk(const QTemporaryDir& dir) {
    const QString db = dir.filePath(QStringLiteral("walk.db"));
    const ProgramRun r = zmpctl({"walk", "--simulate", "--steps", "1", "--record", db});
    return r.exitCode == 0 ? db : QString();
}

} // namespace

class TestZmpctlMessages : public QObject {
    Q_OBJECT
private slots:
    // "no robot answered within 1 s" alone did not say that the device does not exist: the
    // reason is the connection panel's (the transport's, link::explainOpenFault).
    void aDeviceThatDoesNotExistIsNamed() {
        const ProgramRun r = zmpctl(
            {"walk", "--port", "/dev/zmp-no-such-device", "--connect-timeout", "1", "--json"},
            60000);
        QCOMPARE(r.exitCode, 4);
        const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(summary["ended"].toString(), QStringLiteral("no_robot"));
        const QString reason = summary["reason"].toString();
        QVERIFY2(reason.contains("no robot answered within 1 s"), qPrintable(reason));
        QVERIFY2(reason.contains("cannot open zmp-no-such-device"), qPrintable(reason));
        QVERIFY2(reason.contains("no such device"), qPrintable(reason));
    }

    // Qt took "--duration" as --step-length's value and then complained of "1".
    void anOptionWithoutItsValueIsNamed() {
        const ProgramRun r =
            zmpctl({"reference", "--kind", "fixed", "--step-length", "--duration", "1"}, 60000);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--step-length needs a value (it was followed by --duration)"),
                 qPrintable(r.err));
    }

    // "-0" and "-1" were read as options ("Unknown option '0'").
    void aNegativeTimeIsATime() {
        QTemporaryDir dir;
        const QString db = recordedWalk(dir);
        QVERIFY(!db.isEmpty());
        const ProgramRun zero = zmpctl({"session", "mark", db, "-0", "start"}, 60000);
        QVERIFY2(zero.exitCode == 0, qPrintable(zero.err));
        const ProgramRun negative = zmpctl({"session", "mark", db, "-1", "before"}, 60000);
        QCOMPARE(negative.exitCode, 2);
        QVERIFY2(negative.err.contains("outside the session"), qPrintable(negative.err));
        QVERIFY2(!negative.err.contains("Unknown option"), qPrintable(negative.err));
    }

    void aFolderGivenAsARecordingIsSaidToBeOne() {
        QTemporaryDir dir;
        const ProgramRun r = zmpctl({"walk", "--simulate", "--steps", "1", "--record", dir.path()});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains(dir.path() + ": it is a folder"), qPrintable(r.err));
        QVERIFY2(!r.err.contains("exists"), qPrintable(r.err));
    }

    // "exporting F: the output cannot be written" named neither the output nor why.
    void anExportOntoAFullDiskNamesTheFileAndTheReason() {
        QTemporaryDir dir;
        const QString db = recordedWalk(dir);
        QVERIFY(!db.isEmpty());
        const QString csv = dir.filePath(QStringLiteral("x.csv"));
        {
            QFile old(csv);
            QVERIFY(old.open(QIODevice::WriteOnly));
            old.write("the old file\n");
        }
        const ProgramRun r =
            zmpctlWithFilesUpTo({"session", "export", db, "--output", csv}, 64 * 1024);
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(
            r.err.contains("cannot write " + csv + ": " + QString::fromUtf8(std::strerror(EFBIG))),
            qPrintable(r.err));
        QFile old(csv);
        QVERIFY(old.open(QIODevice::ReadOnly));
        QCOMPARE(old.readAll(), QByteArray("the old file\n"));
        QCOMPARE(QDir(dir.path()).entryList({".x.csv*"}, QDir::Hidden | QDir::Files),
                 QStringList());
    }

    // The first write failing left a 4096-byte file that `session info` then called a recording
    // missing its -wal; the console's message named the file twice. What the recorder created
    // goes; the message names the file once.
    void aRecordingThatCannotBeginLeavesNothingBehind() {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("c.db"));
        const ProgramRun r =
            zmpctlWithFilesUpTo({"walk", "--simulate", "--steps", "1", "--record", db}, 0);
        QCOMPARE(r.exitCode, 5);
        QCOMPARE(r.err.count(db), 1);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList());
    }
};

QTEST_GUILESS_MAIN(TestZmpctlMessages)
#include "tst_ZmpctlMessages.moc"
