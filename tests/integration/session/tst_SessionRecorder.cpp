// The Recorder with its real thread and a real file: what the loop's thread records comes back
// whole and in order; a burst of 100 000 samples while the disk is unavailable is queued, not
// dropped, and the producer is not held up; a crash (SIGKILL of a real process) loses nothing
// that was committed, the file alone keeps what was checkpointed, and a crashed recording reads
// in a read-only folder.
#include "tst_Patience.h"
#include "tst_SessionTestData.h"

#include "session/Recorder.h"
#include "session/SessionError.h"
#include "session/SessionReader.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdio>
#include <linux/capability.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <thread>
#include <unistd.h>

using namespace zmp::session;
namespace data = zmp::session::testdata;

namespace {

constexpr int kCrashCommitted = 500;

// Another program holding the session file's write lock: while it does, no commit can happen.
class WriteLock {
public:
    explicit WriteLock(const QString& path) {
        sqlite3_open(path.toUtf8().constData(), &db_);
        ok_ = sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) == SQLITE_OK;
    }
    ~WriteLock() { release(); }
    bool ok() const { return ok_; }
    void release() {
        if (db_) {
            sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
            sqlite3_close(db_);
            db_ = nullptr;
        }
    }

private:
    sqlite3* db_ = nullptr;
    bool ok_ = false;
};

// The one number a query gives, asked of the file by SQLite directly.
int count(const std::string& path, const char* query) {
    sqlite3* db = nullptr;
    sqlite3_stmt* statement = nullptr;
    int n = -1;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
        sqlite3_prepare_v2(db, query, -1, &statement, nullptr) == SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
        n = sqlite3_column_int(statement, 0);
    }
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return n;
}

// The child of the crash tests: records, waits for the commit and the checkpoint after it, says
// so, and waits to be killed.
int crashChild(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    Recorder recorder;
    Recorder::Options options;
    options.flushInterval = std::chrono::milliseconds(20);
    options.checkpointInterval = std::chrono::milliseconds(0); // after every commit
    recorder.open(argv[2], {}, options);
    for (int i = 0; i < kCrashCommitted; ++i) {
        recorder.record(data::sample(i));
    }
    recorder.record(data::event(0));
    QTimer poll; // the commits happen on the recorder's thread; look at its counters
    QObject::connect(&poll, &QTimer::timeout, [&] {
        const RecorderStats stats = recorder.stats();
        if (stats.rowsWritten() == kCrashCommitted + 1 &&
            stats.rowsCheckpointed == kCrashCommitted + 1) {
            poll.stop();
            std::printf("committed\n");
            std::fflush(stdout);
        }
    });
    poll.start(5);
    return QCoreApplication::exec();
}

// While it lives, this thread meets files' permissions even as root (CI runs as root in a
// container): CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH leave its effective set, and come back.
class FolderPermissionsApply {
public:
    FolderPermissionsApply() {
        if (syscall(SYS_capget, &header_, saved_) != 0) {
            return;
        }
        __user_cap_data_struct reduced[2] = {saved_[0], saved_[1]};
        reduced[0].effective &= ~((1u << CAP_DAC_OVERRIDE) | (1u << CAP_DAC_READ_SEARCH));
        ok_ = syscall(SYS_capset, &header_, reduced) == 0;
    }
    ~FolderPermissionsApply() {
        if (ok_) {
            syscall(SYS_capset, &header_, saved_);
        }
    }
    FolderPermissionsApply(const FolderPermissionsApply&) = delete;
    FolderPermissionsApply& operator=(const FolderPermissionsApply&) = delete;

private:
    __user_cap_header_struct header_{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct saved_[2]{};
    bool ok_ = false;
};

bool canCreateIn(const QString& folder) {
    QFile probe(folder + QStringLiteral("/probe"));
    const bool created = probe.open(QIODevice::WriteOnly);
    probe.remove();
    return created;
}

} // namespace

class TestSessionRecorder : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::string path(const char* name) const {
        return dir_.filePath(QString::fromLatin1(name)).toStdString();
    }

private slots:
    void whatTheLoopThreadRecordsComesBackInOrder() {
        const std::string file = path("recorded.db");
        Recorder recorder;
        SessionMetadata metadata;
        metadata.robotId = "sim";
        metadata.values["controller"] = "pd";
        recorder.open(file, metadata);
        std::thread loop([&recorder] { // the balance loop's thread
            for (int i = 0; i < 3000; ++i) {
                QVERIFY(recorder.record(data::sample(i)));
                if (i % 3 == 0 && i / 3 < 100) {
                    QVERIFY(recorder.record(data::event(i / 3)));
                }
                if (i % 40 == 0) {
                    QVERIFY(recorder.record(data::parameterSet(i / 40)));
                }
            }
        });
        loop.join();
        QVERIFY(recorder.close());
        const RecorderStats stats = recorder.stats();
        QCOMPARE(stats.samplesWritten, std::uint64_t{3000});
        QCOMPARE(stats.eventsWritten, std::uint64_t{100});
        QCOMPARE(stats.pending, std::uint64_t{0});
        QCOMPARE(stats.unwritten, std::uint64_t{0});
        QVERIFY(stats.transactions >= 1);
        QCOMPARE(stats.fileBytes,
                 static_cast<std::uint64_t>(QFileInfo(QString::fromStdString(file)).size()));

        SessionReader reader(file);
        QCOMPARE(reader.metadata().robotId, std::string("sim"));
        const auto samples = reader.samples();
        QCOMPARE(samples.size(), std::size_t{3000});
        for (int i = 0; i < 3000; ++i) {
            const QString d =
                data::difference(samples[static_cast<std::size_t>(i)], data::sample(i));
            QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(d)));
        }
        const auto events = reader.events();
        QCOMPARE(events.size(), std::size_t{100});
        for (int i = 0; i < 100; ++i) {
            QVERIFY(
                data::difference(events[static_cast<std::size_t>(i)], data::event(i)).isEmpty());
        }
        const auto sets = reader.parameterSets();
        QCOMPARE(sets.size(), std::size_t{75});
        for (int i = 0; i < 75; ++i) {
            QVERIFY(sets[static_cast<std::size_t>(i)] == data::parameterSet(i));
        }
        // The closed file stands alone: no log beside it.
        QVERIFY(!QFile::exists(QString::fromStdString(file + "-wal")));
    }

    void burstWhileTheDiskIsHeldIsQueuedNotDropped() {
        const std::string file = path("burst.db");
        Recorder recorder;
        recorder.open(file, {});
        WriteLock lock(QString::fromStdString(file)); // from now on no commit can succeed
        QVERIFY(lock.ok());
        constexpr int kBurst = 100'000;
        std::thread loop([&recorder] {
            LoopSample s = data::sample(7);
            for (int i = 0; i < kBurst; ++i) {
                s.period = static_cast<std::uint64_t>(i);
                if (!recorder.record(s)) {
                    return;
                }
            }
        });
        loop.join(); // every record() returned while the writer could not write a single row
        RecorderStats stats = recorder.stats();
        QCOMPARE(stats.rowsWritten(), std::uint64_t{0});
        QCOMPARE(stats.refused, std::uint64_t{0});
        QVERIFY2(stats.queueHighWater > 0 && stats.queueHighWater <= kBurst,
                 qPrintable(QString::number(stats.queueHighWater)));
        lock.release();
        QTRY_COMPARE_WITH_TIMEOUT(recorder.stats().samplesWritten, std::uint64_t{kBurst},
                                  zmp::test::kPatienceMs);
        QVERIFY(recorder.close());
        stats = recorder.stats();
        QCOMPARE(stats.unwritten, std::uint64_t{0});
        QCOMPARE(stats.pending, std::uint64_t{0});

        // Counted by SQLite itself: every period once, in the order recorded.
        QCOMPARE(SessionReader(file).summary().samples, std::uint64_t{kBurst});
        QCOMPARE(count(file, "SELECT count(DISTINCT period) FROM samples"), kBurst);
        QCOMPARE(count(file, "SELECT count(*) FROM samples WHERE period != seq - 1"), 0);
    }

    // The fault: a lock held past the busy timeout (5 s; a loaded machine's burst took longer
    // under asan) failed the recording and dropped everything queued. The rows now wait.
    void aLockHeldPastTheBusyTimeoutKeepsEveryRow() {
        const std::string file = path("held.db");
        Recorder::Options options;
        options.flushInterval = std::chrono::milliseconds(10);
        options.file.busyTimeout_ms = 20;
        Recorder recorder;
        recorder.open(file, {}, options);
        WriteLock lock(QString::fromStdString(file));
        QVERIFY(lock.ok());
        constexpr int kRows = 1000;
        LoopSample s = data::sample(3);
        for (int i = 0; i < kRows / 2; ++i) {
            s.period = static_cast<std::uint64_t>(i);
            QVERIFY(recorder.record(s));
        }
        QTRY_VERIFY_WITH_TIMEOUT(recorder.stats().busyWaits >= 3, zmp::test::kPatienceMs);
        for (int i = kRows / 2; i < kRows; ++i) { // queued behind the rows put back
            s.period = static_cast<std::uint64_t>(i);
            QVERIFY(recorder.record(s));
        }
        QCOMPARE(recorder.stats().failed, false);
        QCOMPARE(recorder.stats().rowsWritten(), std::uint64_t{0});
        lock.release();
        QTRY_COMPARE_WITH_TIMEOUT(recorder.stats().samplesWritten, std::uint64_t{kRows},
                                  zmp::test::kPatienceMs);
        QVERIFY(recorder.close());
        QCOMPARE(recorder.stats().unwritten, std::uint64_t{0});
        QCOMPARE(count(file, "SELECT count(DISTINCT period) FROM samples"), kRows);
        QCOMPARE(count(file, "SELECT count(*) FROM samples WHERE period != seq - 1"), 0);
    }

    // Still held when the session closes: the rows are counted as unwritten and said.
    void aLockHeldThroughTheCloseIsReportedNotSilent() {
        const std::string file = path("held-at-close.db");
        Recorder::Options options;
        options.file.busyTimeout_ms = 20;
        Recorder recorder;
        recorder.open(file, {}, options);
        WriteLock lock(QString::fromStdString(file));
        QVERIFY(lock.ok());
        for (int i = 0; i < 10; ++i) {
            QVERIFY(recorder.record(data::sample(i)));
        }
        QVERIFY(!recorder.close());
        const RecorderStats stats = recorder.stats();
        QVERIFY(stats.failed);
        QCOMPARE(stats.unwritten + stats.samplesWritten, std::uint64_t{10});
        QVERIFY(stats.unwritten > 0);
    }

private:
    // A recording child killed (SIGKILL: no destructor, no close) after its commit and checkpoint.
    void crashedRecording(const std::string& file) {
        QProcess child;
        child.start(QCoreApplication::applicationFilePath(),
                    {QStringLiteral("--crash-child"), QString::fromStdString(file)});
        QVERIFY(child.waitForStarted());
        QByteArray out;
        QTRY_VERIFY_WITH_TIMEOUT((out += child.readAllStandardOutput()).contains("committed") ||
                                     child.state() == QProcess::NotRunning,
                                 30000); // returns at once when done; long for a loaded machine
        QCOMPARE(child.state(), QProcess::Running);
        child.kill();
        QVERIFY(child.waitForFinished());
        QVERIFY(QFile::exists(QString::fromStdString(file + "-wal"))); // it really was cut short
    }

    void verifyCrashedSession(SessionReader& reader) {
        const auto samples = reader.samples();
        QCOMPARE(samples.size(), std::size_t{kCrashCommitted});
        for (int i = 0; i < kCrashCommitted; ++i) {
            QVERIFY(
                data::difference(samples[static_cast<std::size_t>(i)], data::sample(i)).isEmpty());
        }
        QCOMPARE(reader.events().size(), std::size_t{1});
        QVERIFY(!reader.metadata().values.count(metadata_key::kEndTimeUtc)); // never closed
        QVERIFY(!reader.closed());
    }

private slots:
    void crashLosesNothingCommitted() {
        const std::string file = path("crash.db");
        crashedRecording(file);
        if (QTest::currentTestFailed()) {
            return;
        }
        SessionReader reader(file);
        verifyCrashedSession(reader);
        QCOMPARE(reader.warnings().size(), std::size_t{1});
        QVERIFY2(QString::fromStdString(reader.warnings()[0]).contains("did not close"),
                 reader.warnings()[0].c_str());
    }

    // The -wal lost with the crash (a copy of the .db alone): the file itself keeps what was
    // checkpointed, and says that its log is missing.
    void crashWithoutItsLogKeepsWhatWasCheckpointed() {
        const std::string file = path("crash-nolog.db");
        crashedRecording(file);
        if (QTest::currentTestFailed()) {
            return;
        }
        QVERIFY(QFile::remove(QString::fromStdString(file + "-wal")));
        QFile::remove(QString::fromStdString(file + "-shm"));
        SessionReader reader(file);
        verifyCrashedSession(reader);
        QCOMPARE(reader.warnings().size(), std::size_t{1});
        QVERIFY2(
            QString::fromStdString(reader.warnings()[0]).contains("crash-nolog.db-wal is missing"),
            reader.warnings()[0].c_str());
        // Reading left the folder as it was: no empty log made up beside the file.
        QVERIFY(!QFile::exists(QString::fromStdString(file + "-wal")));
    }

    // A crashed recording copied into a read-only folder without its -shm (SQLite can neither
    // find nor create the index), and one without its log either.
    void crashedRecordingReadsInAReadOnlyFolder() {
        const std::string file = path("crash-ro.db");
        crashedRecording(file);
        if (QTest::currentTestFailed()) {
            return;
        }
        const QString folder = dir_.filePath(QStringLiteral("read-only"));
        const QString withLog = dir_.filePath(QStringLiteral("read-only-log"));
        QVERIFY(QDir().mkdir(folder));
        QVERIFY(QDir().mkdir(withLog));
        const QString source = QString::fromStdString(file);
        QVERIFY(QFile::copy(source, folder + QStringLiteral("/alone.db")));
        QVERIFY(QFile::copy(source, withLog + QStringLiteral("/crash.db")));
        QVERIFY(QFile::copy(source + QStringLiteral("-wal"),
                            withLog + QStringLiteral("/crash.db-wal")));
        for (const QString& f : {folder, withLog}) {
            QCOMPARE(::chmod(QFile::encodeName(f).constData(), 0555), 0);
        }
        {
            const FolderPermissionsApply permissions;
            QVERIFY(!canCreateIn(folder));
            SessionReader reader((withLog + QStringLiteral("/crash.db")).toStdString());
            verifyCrashedSession(reader);
            QCOMPARE(reader.path(), (withLog + QStringLiteral("/crash.db")).toStdString());
            SessionReader alone((folder + QStringLiteral("/alone.db")).toStdString());
            verifyCrashedSession(alone);
            QVERIFY(
                QString::fromStdString(alone.warnings().at(0)).contains("alone.db-wal is missing"));
        }
        QVERIFY(!QFile::exists(withLog + QStringLiteral("/crash.db-shm")));
        for (const QString& f : {folder, withLog}) {
            QCOMPARE(::chmod(QFile::encodeName(f).constData(), 0755), 0);
        }
    }

    void recordingOutsideASessionIsRefusedAndCounted() {
        Recorder recorder;
        QVERIFY(!recorder.record(data::sample(0))); // not open yet
        recorder.open(path("refused.db"), {});
        QVERIFY(recorder.record(data::sample(1)));
        QVERIFY(recorder.close());
        QVERIFY(!recorder.record(data::event(0))); // closed
        QCOMPARE(recorder.stats().refused, std::uint64_t{2});
        QCOMPARE(recorder.stats().samplesWritten, std::uint64_t{1});
        QVERIFY_THROWS_EXCEPTION(std::logic_error, recorder.open(path("again.db"), {}));
    }

    void unwritablePathFailsAtOpen() {
        Recorder recorder;
        try {
            recorder.open(path("no-such-dir/session.db"), {});
            QFAIL("opened a session in a directory that does not exist");
        } catch (const SessionError& e) {
            QCOMPARE(e.kind(), SessionError::Kind::Io);
        }
        QVERIFY(!recorder.isOpen());
    }
};

int main(int argc, char** argv) {
    if (argc == 3 && std::strcmp(argv[1], "--crash-child") == 0) {
        return crashChild(argc, argv);
    }
    QCoreApplication app(argc, argv);
    TestSessionRecorder test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_SessionRecorder.moc"
