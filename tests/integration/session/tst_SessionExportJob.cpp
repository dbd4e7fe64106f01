// The console's CSV export in the background (issue 14): session::SessionExportJob writes, on a
// worker thread, byte for byte what `zmpctl session export` prints (the oracle: the real zmpctl,
// run on the same real file), for the whole session and for a time range; its progress rises to
// 1000; a cancelled export leaves no file (nor a temporary one) and an older file as it was; the
// recording and its companions are refused as outputs; an unreadable session and an output that
// cannot be written end in failed(), naming the file.
#include "session/ExportOutput.h"
#include "session/SessionExportJob.h"
#include "session/SessionWriter.h"

#include "tst_ProgramRun.h"
#include "tst_SessionTestData.h"

#include <QDir>
#include <QFile>
#include <QScopeGuard>
#include <QSemaphore>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;
using session::SessionExportJob;

namespace {

void writeSession(const QString& path, int samples) {
    session::SessionMetadata m;
    m.robotId = "sim";
    session::SessionWriter writer(path.toStdString(), m);
    std::vector<session::LoopSample> batch;
    for (int i = 0; i < samples; ++i) {
        batch.push_back(session::testdata::sample(i));
        if (batch.size() == 10000 || i + 1 == samples) {
            writer.write(batch, {});
            batch.clear();
        }
    }
    writer.close("walked");
}

QByteArray contents(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray zmpctlExport(const QStringList& arguments) {
    const auto r =
        test::runProgram(QStringLiteral(ZMPCTL_PATH), QStringList{"session", "export"} + arguments);
    if (r.exitCode != 0) {
        qWarning("zmpctl: %s", qPrintable(r.err));
    }
    return r.out;
}

} // namespace

class TestSessionExportJob : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString session_;

    QString out(const char* name) const { return dir_.filePath(QLatin1String(name)); }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        session_ = dir_.filePath("walk.db");
        writeSession(session_, 1500);
    }

    void wholeSessionIsWhatZmpctlWrites() {
        SessionExportJob job;
        QSignalSpy done(&job, &SessionExportJob::finished);
        QSignalSpy progress(&job, &SessionExportJob::progressed);
        QVERIFY(job.start({session_, out("all.csv"), session::SampleRange::all()}));
        QTRY_VERIFY_WITH_TIMEOUT(done.count() > 0, 60000);
        QCOMPARE(done.first().at(1).toULongLong(), 1500ULL);
        const QByteArray csv = contents(out("all.csv"));
        QCOMPARE(csv.count('\n'), 1501); // the header and a line a sample
        QVERIFY(csv.startsWith("t_s,"));
        QCOMPARE(csv, zmpctlExport({session_}));
        // Its progress rises to the end.
        QVERIFY(progress.size() > 10);
        int last = -1;
        for (const auto& p : progress) {
            QVERIFY(p.at(0).toInt() >= last);
            last = p.at(0).toInt();
        }
        QCOMPARE(last, 1000);
    }

    void timeRangeIsWhatZmpctlWrites() {
        SessionExportJob job;
        QSignalSpy done(&job, &SessionExportJob::finished);
        QVERIFY(job.start({session_, out("range.csv"), session::SampleRange::time(2.0, 5.0)}));
        QTRY_VERIFY_WITH_TIMEOUT(done.count() > 0, 60000);
        QCOMPARE(done.first().at(1).toULongLong(), 301ULL); // 2.00 .. 5.00 s at 100 Hz
        QCOMPARE(contents(out("range.csv")), zmpctlExport({session_, "--from", "2", "--to", "5"}));
    }

    void cancelledLeavesNoFile() {
        SessionExportJob job;
        // Cancelled at its first row, from the worker: whatever the machine's speed.
        connect(&job, &SessionExportJob::progressed, &job, &SessionExportJob::cancel,
                Qt::DirectConnection);
        QSignalSpy cancelled(&job, &SessionExportJob::cancelled);
        QSignalSpy done(&job, &SessionExportJob::finished);
        const QStringList before = QDir(dir_.path()).entryList(QDir::Files);
        QVERIFY(job.start({session_, out("cancelled.csv"), session::SampleRange::all()}));
        QTRY_VERIFY_WITH_TIMEOUT(cancelled.count() > 0, 60000);
        QCOMPARE(done.size(), 0);
        QVERIFY(!QFile::exists(out("cancelled.csv")));
        QCOMPARE(QDir(dir_.path()).entryList(QDir::Files), before); // no temporary file either
    }

    void cancelledKeepsTheOlderFile() {
        const QString path = out("older.csv");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("the older export\n");
        }
        SessionExportJob job;
        connect(&job, &SessionExportJob::progressed, &job, &SessionExportJob::cancel,
                Qt::DirectConnection);
        QSignalSpy cancelled(&job, &SessionExportJob::cancelled);
        QVERIFY(job.start({session_, path, session::SampleRange::all()}));
        QTRY_VERIFY_WITH_TIMEOUT(cancelled.count() > 0, 60000);
        QCOMPARE(contents(path), QByteArray("the older export\n"));
    }

    void refusesTheRecordingAsItsOutput() {
        const QByteArray before = contents(session_);
        SessionExportJob job;
        QString why;
        QVERIFY(!job.start({session_, session_, session::SampleRange::all()}, &why));
        QVERIFY2(why.contains("destroy"), qPrintable(why));
        QVERIFY(!job.start({session_, session_ + "-wal", session::SampleRange::all()}, &why));
        QVERIFY2(why.contains("-wal") || why.contains("wal file"), qPrintable(why));
        const QString link = out("link.db");
        QVERIFY(QFile::link(session_, link));
        QVERIFY(!job.start({session_, link, session::SampleRange::all()}, &why));
        QVERIFY(!job.running());
        QCOMPARE(contents(session_), before);
    }

    // A companion named relative to the working folder, as a shell gives it: weakly_canonical
    // left "walk.db-wal" relative and it never matched the recording's (zmpctl exited 0 and
    // wrote its CSV over the log's name).
    void refusesTheCompanionsByARelativeName() {
        const QString here = QDir::currentPath();
        const auto back = qScopeGuard([&here] { QDir::setCurrent(here); });
        QVERIFY(QDir::setCurrent(dir_.path()));
        for (const char* suffix : {"-wal", "-shm", "-journal"}) {
            const std::string problem =
                session::exportOutputProblem(std::string("walk.db") + suffix, "walk.db");
            QVERIFY2(problem.find("destroy the recording") != std::string::npos, suffix);
            const auto r = test::runProgram(
                QStringLiteral(ZMPCTL_PATH),
                {"session", "export", "walk.db", "--output", QStringLiteral("walk.db") + suffix});
            QCOMPARE(r.exitCode, 2);
            QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("walk.db") + suffix)));
        }
    }

    // The job's signals come from its worker thread, and QSignalSpy counts them there (a direct
    // connection): a signal emitted before wait() begins is counted but does not end the wait
    // (unreadableSessionFails timed out so once under asan with both cores busy). So the tests
    // wait for the count.
    void unreadableSessionFails() {
        const QString bad = out("not-a-session.db");
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray(4096, 'x'));
        }
        SessionExportJob job;
        QSignalSpy failed(&job, &SessionExportJob::failed);
        QVERIFY(job.start({bad, out("bad.csv"), session::SampleRange::all()}));
        QTRY_VERIFY_WITH_TIMEOUT(failed.count() > 0, 60000);
        QVERIFY2(failed.first().at(1).toString().contains("not-a-session.db"),
                 qPrintable(failed.first().at(1).toString()));
        QVERIFY(!QFile::exists(out("bad.csv")));
    }

    void unwritableOutputFails() {
        SessionExportJob job;
        QSignalSpy failed(&job, &SessionExportJob::failed);
        const QString path = out("no-such-folder/x.csv");
        QVERIFY(job.start({session_, path, session::SampleRange::all()}));
        QTRY_VERIFY_WITH_TIMEOUT(failed.count() > 0, 60000);
        QVERIFY2(failed.first().at(1).toString().contains("no-such-folder"),
                 qPrintable(failed.first().at(1).toString()));
    }

    void oneAtATime() {
        SessionExportJob job;
        QSignalSpy done(&job, &SessionExportJob::finished);
        QSignalSpy cancelled(&job, &SessionExportJob::cancelled);
        // Held at its first row until the second start was refused.
        QSemaphore held;
        QSemaphore release;
        bool first = true;
        connect(
            &job, &SessionExportJob::progressed, &job,
            [&] {
                if (first) {
                    first = false;
                    held.release();
                    release.acquire();
                }
            },
            Qt::DirectConnection);
        QVERIFY(job.start({session_, out("first.csv"), session::SampleRange::all()}));
        held.acquire();
        QString why;
        QVERIFY(!job.start({session_, out("second.csv"), session::SampleRange::all()}, &why));
        QVERIFY2(why.contains("under way"), qPrintable(why));
        release.release();
        QTRY_VERIFY_WITH_TIMEOUT(done.count() > 0, 60000);
        QVERIFY(!QFile::exists(out("second.csv")));
    }
};

QTEST_GUILESS_MAIN(TestSessionExportJob)
#include "tst_SessionExportJob.moc"
