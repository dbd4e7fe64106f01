// No command destroys a file it reads (issue 12): `zmpctl session export F --output F` (also
// through a symlink or a hard link), `svr train --output` equal to `--input` and
// `zmp-robot-sim --write-mjcf` onto its `--robot` are refused with exit 2, the input left byte
// for byte as it was; every writer writes through a temporary file renamed into place, so an
// output that cannot be written leaves the old file whole. Oracle: the files' bytes (SHA-256)
// before and after, read here.
#include "session/SessionWriter.h"

#include "tst_ProgramRun.h"
#include "tst_TestFiles.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <unistd.h>

using namespace zmp::session;

namespace {

using Run = zmp::test::ProgramTextRun;
using zmp::test::zmpctlText;

Run robotSim(const QStringList& arguments) {
    return zmp::test::asText(zmp::test::runProgram(QStringLiteral(ZMP_ROBOT_SIM_PATH), arguments));
}

QByteArray hashOf(const QString& path) {
    const QByteArray bytes = zmp::test::readTestFile(path);
    return bytes.isEmpty() ? QByteArray()
                           : QCryptographicHash::hash(bytes, QCryptographicHash::Sha256);
}

void writeSession(const QString& path) {
    SessionMetadata m;
    m.robotId = "sim-1";
    SessionWriter writer(path.toStdString(), m);
    std::vector<LoopSample> samples(50);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        samples[i].period = i;
        samples[i].arrival_ns = 5'000'000'000 + static_cast<std::int64_t>(i) * 10'000'000;
        samples[i].xZmp_m = 0.001 * static_cast<double>(i);
    }
    writer.write(samples, {});
    writer.close();
}

void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

QByteArray trainingCsv() {
    QByteArray csv = "e_m,de_m,correction_rad\n";
    for (int i = 0; i < 60; ++i) {
        const double e = 0.001 * (i % 13) - 0.006;
        const double de = 0.0005 * (i % 7) - 0.0015;
        csv += QByteArray::number(e) + ',' + QByteArray::number(de) + ',' +
               QByteArray::number(-2.0 * e - 0.1 * de) + '\n';
    }
    return csv;
}

} // namespace

class TestZmpctlFiles : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString at(const QString& name) const { return dir_.filePath(name); }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void exportNeverWritesOntoTheRecording_data() {
        QTest::addColumn<QString>("how");
        QTest::newRow("the same name") << "same";
        QTest::newRow("a symlink") << "symlink";
        QTest::newRow("a hard link") << "hardlink";
        QTest::newRow("another spelling") << "dotted";
    }
    void exportNeverWritesOntoTheRecording() {
        QFETCH(QString, how);
        const QString db = at(how + ".db");
        writeSession(db);
        const QByteArray before = hashOf(db);
        QVERIFY(!before.isEmpty());
        QString output = db;
        if (how == QLatin1String("symlink")) {
            output = at(how + "-link.csv");
            QVERIFY(QFile::link(db, output));
        } else if (how == QLatin1String("hardlink")) {
            output = at(how + "-hard.csv");
            QCOMPARE(
                ::link(QFile::encodeName(db).constData(), QFile::encodeName(output).constData()),
                0);
        } else if (how == QLatin1String("dotted")) {
            output = dir_.path() + "/./" + how + ".db";
        }
        const Run r = zmpctlText({"session", "export", db, "--output", output});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--output") && r.err.contains("is the input"), qPrintable(r.err));
        QCOMPARE(hashOf(db), before);
        // Still a recording: it reads as one.
        const Run info = zmpctlText({"session", "info", db, "--json"});
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        QVERIFY(info.out.contains("\"samples\":50"));
    }

    void theWriteAheadLogIsAnInputToo() {
        const QString db = at("wal.db");
        writeSession(db);
        for (const char* suffix : {"-wal", "-shm", "-journal"}) {
            // Named so, whether SQLite has it open now or not (the recording is closed here).
            const Run r = zmpctlText({"session", "export", db, "--output", db + suffix});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains("would destroy the recording"), qPrintable(r.err));
            QVERIFY(!QFile::exists(db + suffix));
        }
    }

    void exportWritesTheWholeFileAndLeavesNoTemporary() {
        const QString db = at("whole.db");
        writeSession(db);
        const QString csv = at("out/whole.csv");
        QVERIFY(QDir().mkpath(at("out")));
        writeText(csv, "old content\n");
        const Run r = zmpctlText({"session", "export", db, "--output", csv});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 51); // the header and 50 samples
        QVERIFY(lines.first().startsWith("t_s,"));
        QCOMPARE(QDir(at("out")).entryList(QDir::Files | QDir::Hidden | QDir::System),
                 QStringList{"whole.csv"});
    }

    void anOutputThatCannotBeWrittenLeavesTheOldFileWhole() {
        const QString db = at("ro.db");
        writeSession(db);
        QVERIFY(QDir().mkpath(at("ro")));
        const QString csv = at("ro/old.csv");
        writeText(csv, "old content\n");
        const QByteArray before = hashOf(csv);
        QVERIFY(QFile::setPermissions(at("ro"), QFile::ReadOwner | QFile::ExeOwner));
        if (::access(QFile::encodeName(at("ro")).constData(), W_OK) == 0) {
            QFile::setPermissions(at("ro"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
            QSKIP("this user writes into a read-only folder (root): nothing to test");
        }
        const Run r = zmpctlText({"session", "export", db, "--output", csv});
        QFile::setPermissions(at("ro"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains(csv), qPrintable(r.err));
        QCOMPARE(hashOf(csv), before);
    }

    void svrTrainNeverWritesOntoItsInput_data() {
        QTest::addColumn<QString>("input");
        QTest::addColumn<QString>("model");
        QTest::addColumn<bool>("linked"); // the input reached through a symlink
        QTest::newRow("the model") << "teach.csv"
                                   << "teach.csv" << false;
        QTest::newRow("the scaling") << "teach.scale"
                                     << "teach" << false;
        QTest::newRow("the sidecar") << "teach.meta"
                                     << "teach" << false;
        QTest::newRow("the model, by a link") << "teach.csv"
                                              << "link.svr" << true;
    }
    void svrTrainNeverWritesOntoItsInput() {
        QFETCH(QString, input);
        QFETCH(QString, model);
        QFETCH(bool, linked);
        QTemporaryDir dir;
        writeText(dir.filePath(input), trainingCsv());
        const QByteArray before = hashOf(dir.filePath(input));
        if (linked) {
            QVERIFY(QFile::link(dir.filePath(input), dir.filePath(model)));
        }
        const Run r = zmpctlText({"svr", "train", "--input", dir.filePath(input), "--output",
                                  dir.filePath(model), "--quiet"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("is the input"), qPrintable(r.err));
        QCOMPARE(hashOf(dir.filePath(input)), before);
    }

    void mjcfIsNeverWrittenOntoTheRobotDescription() {
        const QString robot = at("robot.json");
        QVERIFY(
            QFile::copy(QStringLiteral(ZMP_SOURCE_DIR "/resources/robot/paper-robot.json"), robot));
        const QByteArray before = hashOf(robot);
        const Run r = robotSim({"--robot", robot, "--write-mjcf", robot});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("is the input"), qPrintable(r.err));
        QCOMPARE(hashOf(robot), before);
        const Run ok = robotSim({"--robot", robot, "--write-mjcf", at("robot.xml")});
        QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
        QFile xml(at("robot.xml"));
        QVERIFY(xml.open(QIODevice::ReadOnly));
        QVERIFY(xml.readAll().contains("<mujoco"));
    }
};

QTEST_GUILESS_MAIN(TestZmpctlFiles)
#include "tst_ZmpctlFiles.moc"
