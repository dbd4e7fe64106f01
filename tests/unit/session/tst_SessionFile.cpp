// Session files through real files in a temporary directory: write, read back exactly, ranges,
// metadata, CSV export; and untrusted files refused with the right kind and message.
#include "tst_SessionTestData.h"

#include "session/CsvExport.h"
#include "session/SessionAnnotator.h"
#include "session/SessionError.h"
#include "session/SessionReader.h"
#include "session/SessionSchema.h"
#include "session/SessionWriter.h"

#include "core/Version.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <numbers>
#include <set>
#include <sqlite3.h>
#include <sstream>

using namespace zmp::session;
namespace data = zmp::session::testdata;

namespace {

constexpr int kSamples = 2000;
constexpr int kEvents = 40;

SessionMetadata someMetadata() {
    SessionMetadata m;
    m.robotId = "paper-biped-01";
    m.values["robot_description"] = "{\"name\": \"biped\", \"mass_kg\": 2.3,\n \"note\": \"ü\"}";
    m.values["controller"] = "svr";
    m.values["parameters"] = "{\"alpha\": 0.125, \"H\": 0.45}";
    return m;
}

// A closed session of kSamples samples and kEvents events, written in batches of 100.
void writeSession(const QString& path, int samples = kSamples, int events = kEvents) {
    SessionWriter writer(path.toStdString(), someMetadata());
    std::vector<LoopSample> batch;
    for (int i = 0; i < samples; ++i) {
        batch.push_back(data::sample(i));
        if (batch.size() == 100 || i == samples - 1) {
            writer.write(batch, {});
            batch.clear();
        }
    }
    std::vector<SessionEvent> e;
    for (int i = 0; i < events; ++i) {
        e.push_back(data::event(i));
    }
    writer.write({}, e);
    writer.close();
}

// Runs SQL on a file with SQLite itself, as another program would.
void sql(const QString& path, const char* statement) {
    sqlite3* db = nullptr;
    QCOMPARE(sqlite3_open(path.toUtf8().constData(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, statement, nullptr, nullptr, &error);
    const QString message = QString::fromUtf8(error ? error : "");
    sqlite3_free(error);
    sqlite3_close(db);
    QVERIFY2(rc == SQLITE_OK, qPrintable(message));
}

// The SessionError a reader of `path` throws; its kind and message.
struct Refusal {
    bool thrown = false;
    SessionError::Kind kind = SessionError::Kind::Io;
    QString message;
};

Refusal refusalOf(const QString& path, bool readEverything = false) {
    try {
        SessionReader reader(path.toStdString());
        if (readEverything) {
            reader.samples();
            reader.events();
        }
    } catch (const SessionError& e) {
        return {true, e.kind(), QString::fromUtf8(e.what())};
    }
    return {};
}

#define QVERIFY_REFUSED(refusal, expectedKind, text)                                               \
    do {                                                                                           \
        const Refusal r_ = (refusal);                                                              \
        QVERIFY2(r_.thrown, "the file was accepted");                                              \
        QVERIFY2(r_.kind == (expectedKind), qPrintable(r_.message));                               \
        QVERIFY2(r_.message.contains(QStringLiteral(text)), qPrintable(r_.message));               \
    } while (false)

void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

} // namespace

class TestSessionFile : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

private slots:
    void samplesAndEventsReadBackExactly() {
        const QString file = path("roundtrip.db");
        writeSession(file);
        SessionReader reader(file.toStdString());
        QCOMPARE(reader.schemaVersion(), kSchemaVersion);
        const auto samples = reader.samples();
        QCOMPARE(samples.size(), std::size_t{kSamples});
        for (int i = 0; i < kSamples; ++i) {
            const QString d =
                data::difference(samples[static_cast<std::size_t>(i)], data::sample(i));
            QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(d)));
        }
        const auto events = reader.events();
        QCOMPARE(events.size(), std::size_t{kEvents});
        for (int i = 0; i < kEvents; ++i) {
            const QString d = data::difference(events[static_cast<std::size_t>(i)], data::event(i));
            QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("event %1: %2").arg(i).arg(d)));
        }
    }

    void parameterSetsReadBackInOrder() {
        const QString file = path("parameters.db");
        {
            SessionWriter writer(file.toStdString(), someMetadata());
            writer.write(std::vector{data::sample(0)}, {},
                         std::vector{data::parameterSet(0), data::parameterSet(1)});
            writer.write({}, {}, std::vector{data::parameterSet(2)});
            writer.close();
        }
        SessionReader reader(file.toStdString());
        QCOMPARE(reader.schemaVersion(), kSchemaVersion);
        QVERIFY(reader.canRerun());
        QVERIFY(reader.limitations().empty());
        const auto sets = reader.parameterSets();
        QCOMPARE(sets.size(), std::size_t{3});
        for (int i = 0; i < 3; ++i) {
            QVERIFY(sets[static_cast<std::size_t>(i)] == data::parameterSet(i));
        }
        // Version 1 twice: its immediate changes, then its step-boundary ones.
        QCOMPARE(sets[0].version, sets[1].version);
    }

    // A file of schema 1 (no raw counts, no servo flag, no parameter sets, no markers) opens,
    // reads what it has, and says what it cannot do.
    void aSchema1FileOpensAndSaysWhatItCannotDo() {
        const QString file = path("schema1.db");
        writeSession(file, 30, 2);
        sql(file, "ALTER TABLE samples DROP COLUMN force_count_l0; "
                  "ALTER TABLE samples DROP COLUMN force_count_l1; "
                  "ALTER TABLE samples DROP COLUMN force_count_l2; "
                  "ALTER TABLE samples DROP COLUMN force_count_l3; "
                  "ALTER TABLE samples DROP COLUMN force_count_r0; "
                  "ALTER TABLE samples DROP COLUMN force_count_r1; "
                  "ALTER TABLE samples DROP COLUMN force_count_r2; "
                  "ALTER TABLE samples DROP COLUMN force_count_r3; "
                  "ALTER TABLE samples DROP COLUMN servo_reported; "
                  "ALTER TABLE samples DROP COLUMN com_error_m; "
                  "ALTER TABLE samples DROP COLUMN delta_com_error_m; "
                  "DROP TABLE parameter_sets; DROP TABLE markers; PRAGMA user_version = 1");
        SessionReader reader(file.toStdString());
        QCOMPARE(reader.schemaVersion(), 1);
        QVERIFY(!reader.canRerun());
        const QString limits = QString::fromStdString(reader.limitations());
        QVERIFY2(limits.contains(QStringLiteral("cannot be re-run")), qPrintable(limits));
        QVERIFY2(limits.contains(QStringLiteral("read-only")), qPrintable(limits));
        QVERIFY(reader.parameterSets().empty());
        QVERIFY(reader.markers().empty());
        const auto samples = reader.samples();
        QCOMPARE(samples.size(), std::size_t{30});
        for (int i = 0; i < 30; ++i) {
            LoopSample expected = data::sample(i);
            expected.forceCounts = {}; // what schema 1 did not keep
            expected.servoReported = false;
            expected.comError_m = 0;
            expected.deltaComError_m = 0;
            const QString d = data::difference(samples[static_cast<std::size_t>(i)], expected);
            QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(d)));
        }
        QCOMPARE(reader.events().size(), std::size_t{2});
        QVERIFY_THROWS_EXCEPTION(SessionError, SessionAnnotator(file.toStdString()));
        // Its export has no column it never recorded.
        std::ostringstream csv;
        QCOMPARE(exportSamplesCsv(reader, SampleRange::all(), csv), std::size_t{30});
        const QString header = QString::fromStdString(csv.str().substr(0, csv.str().find('\n')));
        QVERIFY2(!header.contains(QStringLiteral("force_count")) &&
                     !header.contains(QStringLiteral("servo_reported")) &&
                     header.contains(QStringLiteral(",robot_status,force_l0_N,")),
                 qPrintable(header));
        // A schema 2 file that lacks a table of schema 2 is not taken for a schema 1 file.
        const QString partial = path("partial.db");
        writeSession(partial, 3, 0);
        sql(partial, "DROP TABLE markers");
        QVERIFY_REFUSED(refusalOf(partial), SessionError::Kind::NotASession, "no table 'markers'");
    }

    // A file of schema 2 (no CoM error per sample) opens, reads its samples with the CoM's
    // error 0, can be re-run and annotated, and exports no column it never recorded.
    void aSchema2FileReadsWithoutTheCoMError() {
        const QString file = path("schema2.db");
        writeSession(file, 30, 2);
        sql(file, "ALTER TABLE samples DROP COLUMN com_error_m; "
                  "ALTER TABLE samples DROP COLUMN delta_com_error_m; PRAGMA user_version = 2");
        {
            SessionReader reader(file.toStdString());
            QCOMPARE(reader.schemaVersion(), 2);
            QVERIFY(reader.canRerun());
            QVERIFY(reader.limitations().empty());
            const auto samples = reader.samples();
            QCOMPARE(samples.size(), std::size_t{30});
            for (int i = 0; i < 30; ++i) {
                LoopSample expected = data::sample(i);
                expected.comError_m = 0;
                expected.deltaComError_m = 0;
                const QString d = data::difference(samples[static_cast<std::size_t>(i)], expected);
                QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(d)));
            }
            std::ostringstream csv;
            QCOMPARE(exportSamplesCsv(reader, SampleRange::all(), csv), std::size_t{30});
            const QString header =
                QString::fromStdString(csv.str().substr(0, csv.str().find('\n')));
            QVERIFY2(!header.contains(QStringLiteral("com_error")) &&
                         header.contains(QStringLiteral(",delta_error_m,correction_deg,")),
                     qPrintable(header));
        }
        SessionAnnotator annotator(file.toStdString());
        annotator.setNote("still writable");
    }

    void notesAndMarkersGoIntoTheFile() {
        const QString file = path("annotated.db");
        writeSession(file, 300, 0); // 2.99 s
        {
            SessionAnnotator annotator(file.toStdString());
            QVERIFY(std::abs(annotator.duration_s() - 2.99) < 1e-9);
            annotator.setNote("first try");
            annotator.setNote("pushed at 1 s, ü"); // replaces
            annotator.addMarker(2.5, "slipped");
            annotator.addMarker(1.0, "push");
            annotator.addMarker(2.99, "end");
            QVERIFY_THROWS_EXCEPTION(SessionError, annotator.addMarker(3.5, "after the end"));
            QVERIFY_THROWS_EXCEPTION(SessionError, annotator.addMarker(-0.1, "before"));
            QVERIFY_THROWS_EXCEPTION(SessionError, annotator.addMarker(std::nan(""), "nan"));
            QVERIFY_THROWS_EXCEPTION(SessionError, annotator.setNote(std::string(
                                                       SessionAnnotator::kMaxTextBytes + 1, 'x')));
        }
        SessionReader reader(file.toStdString());
        QCOMPARE(reader.metadata().values.at(metadata_key::kNote), std::string("pushed at 1 s, ü"));
        const auto markers = reader.markers();
        QCOMPARE(markers.size(), std::size_t{3});
        QCOMPARE(markers[0].time_s, 1.0); // by time
        QCOMPARE(markers[0].text, std::string("push"));
        QCOMPARE(markers[1].text, std::string("slipped"));
        QCOMPARE(markers[2].time_s, 2.99);
        QVERIFY(
            QDateTime::fromString(QString::fromStdString(markers[0].addedUtc), Qt::ISODateWithMs)
                .isValid());
        QCOMPARE(reader.samples().size(), std::size_t{300}); // nothing else touched
        SessionAnnotator(file.toStdString()).setNote("");
        QVERIFY(!SessionReader(file.toStdString()).metadata().values.count(metadata_key::kNote));
    }

    void onlyClosedCurrentSessionsTakeNotes() {
        const QString open = path("still-open.db");
        SessionWriter writer(open.toStdString(), someMetadata());
        writer.write(std::vector{data::sample(0)}, {});
        const Refusal refusal = [&] {
            try {
                SessionAnnotator a(open.toStdString());
            } catch (const SessionError& e) {
                return Refusal{true, e.kind(), QString::fromUtf8(e.what())};
            }
            return Refusal{};
        }();
        QVERIFY_REFUSED(refusal, SessionError::Kind::InvalidValue, "did not close");
    }

    void metadataReadsBackWithTheFixedKeysFilledIn() {
        const QString file = path("metadata.db");
        writeSession(file, 1, 0);
        SessionReader reader(file.toStdString());
        const SessionMetadata& m = reader.metadata();
        QCOMPARE(QString::fromStdString(m.softwareVersion), QString::fromUtf8(zmp::kVersion));
        QCOMPARE(QString::fromStdString(m.robotId), QStringLiteral("paper-biped-01"));
        const QDateTime start =
            QDateTime::fromString(QString::fromStdString(m.startTimeUtc), Qt::ISODateWithMs);
        QVERIFY2(start.isValid(), m.startTimeUtc.c_str());
        QVERIFY(std::abs(start.secsTo(QDateTime::currentDateTimeUtc())) < 3600);
        auto values = m.values;
        QVERIFY(values.count(metadata_key::kEndTimeUtc)); // closed properly
        QVERIFY(values.count(metadata_key::kSummary));
        values.erase(metadata_key::kEndTimeUtc);
        values.erase(metadata_key::kSummary);
        QVERIFY(values == someMetadata().values);
    }

    void rangesSelectInOrder() {
        const QString file = path("ranges.db");
        writeSession(file, 300, 3);
        SessionReader reader(file.toStdString());
        // The events start 1 ns after the first sample: the first sample is the time origin.
        QCOMPARE(reader.timeOrigin_ns(), data::kFirstArrival_ns);
        const auto byPeriod = reader.samples(SampleRange::periods(1005, 1010));
        QCOMPARE(byPeriod.size(), std::size_t{6});
        for (std::size_t k = 0; k < byPeriod.size(); ++k) {
            QCOMPARE(byPeriod[k].period, 1005 + k);
        }
        // Samples every 10 ms: [0.05 s, 0.1 s] holds samples 5..10.
        const auto byTime = reader.samples(SampleRange::time(0.05, 0.1));
        QCOMPARE(byTime.size(), std::size_t{6});
        QCOMPARE(byTime.front().period, std::uint64_t{1005});
        QCOMPARE(byTime.back().period, std::uint64_t{1010});
        QVERIFY(reader.samples(SampleRange::periods(5000, 6000)).empty());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SampleRange::time(1, 0));
    }

    void summaryCountsRowsDurationAndSteps() {
        const QString file = path("summary.db");
        const int n = 250;
        writeSession(file, n, 7);
        std::set<int> walkedSteps; // steps with a walking or stopping sample
        for (int i = 0; i < n; ++i) {
            const LoopSample s = data::sample(i);
            if (s.state == LoopState::Walking || s.state == LoopState::Stopping) {
                walkedSteps.insert(s.step);
            }
        }
        SessionReader reader(file.toStdString());
        const SessionSummary s = reader.summary();
        QCOMPARE(s.samples, std::uint64_t{n});
        QCOMPARE(s.events, std::uint64_t{7});
        QCOMPARE(s.firstPeriod, std::uint64_t{1000});
        QCOMPARE(s.lastPeriod, std::uint64_t{1000 + n - 1});
        QVERIFY(std::abs(s.duration_s - (n - 1) * 0.01) < 1e-9);
        QCOMPARE(s.steps, walkedSteps.size());
    }

    void csvNamesEveryUnitAndGivesAnglesInDegrees() {
        const QString file = path("csv.db");
        writeSession(file, 20, 2);
        SessionReader reader(file.toStdString());
        std::ostringstream out;
        QCOMPARE(exportSamplesCsv(reader, SampleRange::all(), out), std::size_t{20});
        const QStringList lines =
            QString::fromStdString(out.str()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 21);
        const QStringList header = lines[0].split(QLatin1Char(','));
        QCOMPARE(header.first(), QStringLiteral("t_s"));
        // Every column names its unit, except the counts and codes listed here.
        const QStringList unitless{
            "period",         "sensor_sequence", "parameter_version", "state",
            "step",           "phase",           "support_foot",      "robot_status",
            "force_count_l0", "force_count_l1",  "force_count_l2",    "force_count_l3",
            "force_count_r0", "force_count_r1",  "force_count_r2",    "force_count_r3",
            "servo_reported"};
        const QStringList units{"_s", "_ns", "_m", "_N", "_deg"};
        for (const QString& name : header) {
            const bool named = std::any_of(units.begin(), units.end(),
                                           [&](const QString& u) { return name.endsWith(u); });
            QVERIFY2(named || unitless.contains(name), qPrintable(name));
            QVERIFY2(!name.endsWith(QStringLiteral("_rad")), qPrintable(name));
        }
        const int theta = static_cast<int>(header.indexOf(QStringLiteral("theta_torso_deg")));
        const int hip = static_cast<int>(header.indexOf(QStringLiteral("command_hip_left_deg")));
        const int xZmp = static_cast<int>(header.indexOf(QStringLiteral("x_zmp_m")));
        const int xCom = static_cast<int>(header.indexOf(QStringLiteral("x_com_ref_m")));
        QVERIFY(theta > 0 && hip > 0 && xZmp > 0 && xCom > 0);
        for (int i = 0; i < 20; ++i) {
            const QStringList cells = lines[i + 1].split(QLatin1Char(','));
            QCOMPARE(cells.size(), header.size());
            const LoopSample s = data::sample(i);
            QCOMPARE(cells[0].toDouble(), i / 100.0); // i periods of 10 ms
            QCOMPARE(cells[theta].toDouble(), s.thetaTorso_rad * 180 / std::numbers::pi);
            QCOMPARE(cells[hip].toDouble(), s.jointCommand_rad[0] * 180 / std::numbers::pi);
            QCOMPARE(cells[xZmp].toDouble(), s.xZmp_m); // shortest form reads back exactly
            QCOMPARE(cells[xCom].isEmpty(), std::isnan(s.xComRef_m)); // NaN: an empty cell
        }
    }

    void eventCsvQuotesText() {
        const QString file = path("events.db");
        writeSession(file, 3, 2);
        SessionReader reader(file.toStdString());
        std::ostringstream out;
        QCOMPARE(exportEventsCsv(reader, out), std::size_t{2});
        const std::string csv = out.str();
        QVERIFY(csv.starts_with("t_s,time_ns,period,kind,text\n"));
        // event 1: kind 1 (parameter), 30 ms after the origin plus 1 ns, the quotes doubled.
        const std::string second = "0.030000001," + std::to_string(data::event(1).time_ns) +
                                   ",1003,parameter,\"event 1: \"\"quoted\"\", comma, ünïcode, "
                                   "α = 0.125\nnew line\"\n";
        QVERIFY2(csv.ends_with(second), csv.c_str());
    }

    void documentationNamesEveryColumn() {
        QFile doc(QStringLiteral(ZMP_SOURCE_DIR "/docs/session-format.md"));
        QVERIFY(doc.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(doc.readAll());
        for (const TableShape& table : sessionTables()) {
            for (const ColumnShape& c : table.columns) {
                QVERIFY2(text.contains(QStringLiteral("`%1`").arg(QString::fromStdString(c.name))),
                         c.name.c_str());
            }
        }
        for (const QString& name : QString::fromStdString(sampleCsvHeader()).split(',')) {
            QVERIFY2(text.contains(QStringLiteral("`%1`").arg(name)), qPrintable(name));
        }
        QVERIFY(text.contains(QStringLiteral("user_version = %1").arg(kSchemaVersion)));
    }

    void writerRefusesToOverwriteUnlessAsked() {
        const QString file = path("exists.db");
        writeBytes(file, "something precious");
        try {
            SessionWriter writer(file.toStdString(), {});
            QFAIL("an existing file was overwritten");
        } catch (const SessionError& e) {
            QCOMPARE(e.kind(), SessionError::Kind::Io);
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("exists")));
        }
        SessionWriter::Options replace;
        replace.replaceExisting = true;
        SessionWriter writer(file.toStdString(), {}, replace);
        writer.write(std::vector{data::sample(0)}, {});
        writer.close();
        QCOMPARE(SessionReader(file.toStdString()).samples().size(), std::size_t{1});
    }

    void writerRefusesReservedMetadataKeys() {
        SessionMetadata m;
        m.values[metadata_key::kRobotId] = "x";
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 SessionWriter(path("reserved.db").toStdString(), m));
    }

    void missingFileAndDirectoryAreIoErrors() {
        QVERIFY_REFUSED(refusalOf(path("no-such.db")), SessionError::Kind::Io, "no such file");
        QVERIFY_REFUSED(refusalOf(dir_.path()), SessionError::Kind::Io, "not a regular file");
        QVERIFY_THROWS_EXCEPTION(SessionError,
                                 SessionWriter(path("no-dir/session.db").toStdString(), {}));
    }

    void foreignFilesAreNotSessions() {
        const QString text = path("text.db");
        writeBytes(text, "t_s,x_zmp_m\n0,0.01\n");
        QVERIFY_REFUSED(refusalOf(text), SessionError::Kind::NotASession, "not an SQLite database");
        const QString empty = path("empty.db");
        writeBytes(empty, {});
        QVERIFY_REFUSED(refusalOf(empty), SessionError::Kind::NotASession, "empty");
        const QString other = path("other.db");
        sql(other, "CREATE TABLE samples (x REAL); INSERT INTO samples VALUES (1.5)");
        QVERIFY_REFUSED(refusalOf(other), SessionError::Kind::NotASession, "another application");
    }

    // A recording still open (or killed): the .db copied alone, without its -wal. Its identity
    // and schema were checkpointed at creation, so it reads as the empty session it was then and
    // says that its log is missing.
    void aRecordingWithoutItsLogSaysSo() {
        const QString file = path("open.db");
        const QString alone = path("open-alone.db");
        {
            SessionWriter writer(file.toStdString(), someMetadata());
            writer.write(std::vector{data::sample(0)}, {}); // only in the log
            QVERIFY(QFile::copy(file, alone));
        }
        SessionReader reader(alone.toStdString());
        QCOMPARE(reader.metadata().robotId, std::string("paper-biped-01"));
        QCOMPARE(reader.samples().size(), std::size_t{0});
        QVERIFY(!reader.closed());
        QCOMPARE(reader.warnings().size(), std::size_t{1});
        QVERIFY2(
            QString::fromStdString(reader.warnings()[0]).contains("open-alone.db-wal is missing"),
            reader.warnings()[0].c_str());
        QVERIFY(!QFile::exists(alone + QStringLiteral("-wal"))); // none made up by reading
    }

    // A recording of schema 1's writer (no checkpoint at creation) killed, its .db alone: all
    // of it, its identity too, is in the missing log. Not "another application's database".
    void aFileWhoseWholeContentIsInItsMissingLogNamesTheLog() {
        const QString file = path("all-in-log.db");
        const QString alone = path("all-in-log-alone.db");
        sqlite3* db = nullptr;
        QCOMPARE(sqlite3_open(file.toUtf8().constData(), &db), SQLITE_OK);
        QCOMPARE(sqlite3_exec(db,
                              "PRAGMA journal_mode=WAL; PRAGMA wal_autocheckpoint=0; BEGIN; "
                              "PRAGMA application_id=1515081811; PRAGMA user_version=1; "
                              "CREATE TABLE metadata (key TEXT PRIMARY KEY NOT NULL, value TEXT "
                              "NOT NULL) STRICT; COMMIT",
                              nullptr, nullptr, nullptr),
                 SQLITE_OK);
        const bool copied = QFile::copy(file, alone);
        sqlite3_close(db);
        QVERIFY(copied);
        QVERIFY_REFUSED(refusalOf(alone), SessionError::Kind::Corrupt,
                        "its write-ahead log all-in-log-alone.db-wal is missing");
        QVERIFY(!QFile::exists(alone + QStringLiteral("-wal")));
    }

    void newerSchemaIsRefused() {
        const QString file = path("newer.db");
        writeSession(file, 5, 0);
        static_assert(kSchemaVersion == 3, "the version one newer than this program's below");
        sql(file, "PRAGMA user_version = 4");
        QVERIFY_REFUSED(refusalOf(file), SessionError::Kind::NewerSchema, "schema version 4");
    }

    void wrongTableShapeIsRefused() {
        const QString dropped = path("dropped-column.db");
        writeSession(dropped, 5, 0);
        sql(dropped, "ALTER TABLE samples DROP COLUMN x_zmp_m");
        QVERIFY_REFUSED(refusalOf(dropped), SessionError::Kind::NotASession, "'x_zmp_m REAL'");
        const QString noEvents = path("no-events.db");
        writeSession(noEvents, 5, 0);
        sql(noEvents, "DROP TABLE events");
        QVERIFY_REFUSED(refusalOf(noEvents), SessionError::Kind::NotASession, "no table 'events'");
        const QString view = path("view.db");
        writeSession(view, 5, 0);
        sql(view, "DROP TABLE events; CREATE VIEW events AS SELECT * FROM metadata");
        QVERIFY_REFUSED(refusalOf(view), SessionError::Kind::NotASession, "no table 'events'");
    }

    void truncatedFileIsRefused() {
        const QString file = path("truncated.db");
        writeSession(file);
        QFile f(file);
        const qint64 size = f.size();
        QVERIFY(size > 16 * 4096);
        QVERIFY(f.resize(size / 2));
        QVERIFY_REFUSED(refusalOf(file), SessionError::Kind::Corrupt, "truncated");
        QVERIFY(f.resize(size / 2 - 100)); // cut mid-page
        QVERIFY_REFUSED(refusalOf(file), SessionError::Kind::Corrupt, "truncated");
        QVERIFY(f.resize(60)); // less than the header
        QVERIFY_REFUSED(refusalOf(file), SessionError::Kind::Corrupt, "truncated");
    }

    void overwrittenPagesAreRefused() {
        const QString file = path("damaged.db");
        writeSession(file);
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadWrite));
        const qint64 size = f.size();
        QVERIFY(f.seek((size / 4096 / 2) * 4096)); // a page in the middle: the samples' b-tree
        f.write(QByteArray(4096, '\xa5'));
        f.close();
        QVERIFY_REFUSED(refusalOf(file, true), SessionError::Kind::Corrupt, "damaged");
    }

    void impossibleValuesAreRefused() {
        const QString file = path("bad-state.db");
        writeSession(file, 5, 1);
        sql(file, "UPDATE samples SET state = 9 WHERE period = 1003");
        QVERIFY_REFUSED(refusalOf(file, true), SessionError::Kind::InvalidValue,
                        "state = 9 is out of range [0, 5]");
        const QString kind = path("bad-kind.db");
        writeSession(kind, 5, 1);
        sql(kind, "UPDATE events SET kind = 77");
        QVERIFY_REFUSED(refusalOf(kind, true), SessionError::Kind::InvalidValue, "kind = 77");
    }
};

QTEST_GUILESS_MAIN(TestSessionFile)
#include "tst_SessionFile.moc"
