#include "session/SessionWriter.h"

#include "session/InsertSql.h"
#include "session/SessionSchema.h"

#include "core/Version.h"

#include <QDateTime>

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace zmp::session {

namespace {

std::string insertMetadataSql() {
    const TableShape& shape = sessionTable("metadata");
    return "INSERT OR REPLACE INTO metadata (" + columnList(shape, true) + ") VALUES (" +
           placeholders(shape.columns.size()) + ")";
}

std::string nowUtc() {
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

void insertMetadata(SqliteStatement& insert, const std::string& key, const std::string& value) {
    insert.bind(1, key);
    insert.bind(2, value);
    insert.step();
    insert.reset();
}

SessionMetadata completed(SessionMetadata metadata) {
    for (const char* key :
         {metadata_key::kSoftwareVersion, metadata_key::kStartTimeUtc, metadata_key::kRobotId,
          metadata_key::kEndTimeUtc, metadata_key::kSummary}) {
        if (metadata.values.count(key)) {
            throw std::invalid_argument(std::string("session metadata: '") + key +
                                        "' is a fixed key, not a free-form one");
        }
    }
    if (metadata.softwareVersion.empty()) {
        metadata.softwareVersion = kVersion;
    }
    if (metadata.startTimeUtc.empty()) {
        metadata.startTimeUtc = nowUtc();
    }
    return metadata;
}

// Copies what the log holds into the file without waiting for readers or writers (PASSIVE);
// true when all of it was copied.
bool checkpointPassive(SqliteDatabase& db) {
    SqliteStatement checkpoint = db.prepare("PRAGMA wal_checkpoint(PASSIVE)");
    // One row: busy (0 or 1), frames in the log, frames checkpointed (sqlite.org/pragma.html).
    return checkpoint.step() && checkpoint.integer(0) == 0 &&
           checkpoint.integer(1) == checkpoint.integer(2);
}

SqliteDatabase createSchema(const std::string& path, const SessionMetadata& metadata,
                            const SessionWriter::Options& options);

// A new session file: refuses or clears an existing file (and the log files SQLite keeps beside
// it), then creates the schema and writes the metadata in one transaction.
SqliteDatabase createSession(const std::string& path, const SessionMetadata& metadata,
                             const SessionWriter::Options& options) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw SessionError(SessionError::Kind::Io,
                           path +
                               ": it is a folder; a session is recorded into a file (name one "
                               "inside it, e.g. " +
                               (std::filesystem::path(path) / "walk.db").string() + ")");
    }
    if (std::filesystem::exists(path, ec)) {
        if (!options.replaceExisting) {
            throw SessionError(SessionError::Kind::Io,
                               path + ": the file exists; a session is never written over one");
        }
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
            std::filesystem::remove(path + suffix, ec);
            if (ec) {
                throw SessionError(SessionError::Kind::Io,
                                   path + suffix + ": cannot remove: " + ec.message());
            }
        }
    }
    // What this call creates, it removes when it fails (a full disk at the first COMMIT left a
    // 4096-byte file that `session info` then took for a recording without its -wal); what was
    // there before it is never touched.
    std::vector<std::string> created;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
        if (!std::filesystem::exists(path + suffix, ec)) {
            created.push_back(path + suffix);
        }
    }
    try {
        return createSchema(path, metadata, options);
    } catch (const SessionError&) {
        for (const std::string& file : created) {
            std::filesystem::remove(file, ec);
        }
        throw;
    }
}

SqliteDatabase createSchema(const std::string& path, const SessionMetadata& metadata,
                            const SessionWriter::Options& options) {
    SqliteDatabase db(path, SqliteDatabase::Mode::Create);
    // WAL: readers (replay, `zmpctl session info` while recording) never block the writer, a
    // commit is one append to the log, and a crash loses nothing that was committed.
    db.exec("PRAGMA journal_mode=WAL");
    db.exec(options.syncEveryCommit ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
    db.exec(("PRAGMA busy_timeout=" + std::to_string(options.busyTimeout_ms)).c_str());
    SqliteTransaction transaction(db);
    db.exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
    db.exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
    db.exec(schemaSql().c_str());
    {
        SqliteStatement insert = db.prepare(insertMetadataSql());
        insertMetadata(insert, metadata_key::kSoftwareVersion, metadata.softwareVersion);
        insertMetadata(insert, metadata_key::kStartTimeUtc, metadata.startTimeUtc);
        insertMetadata(insert, metadata_key::kRobotId, metadata.robotId);
        for (const auto& [key, value] : metadata.values) {
            insertMetadata(insert, key, value);
        }
    }
    transaction.commit();
    // The file's identity and schema into the file itself at once: should the recorder be
    // killed, the .db alone is still a session (empty), never "another application's database".
    checkpointPassive(db);
    return db;
}

} // namespace

SessionWriter::SessionWriter(const std::string& path, const SessionMetadata& metadata)
    : SessionWriter(path, metadata, Options{}) {}

SessionWriter::SessionWriter(const std::string& path, const SessionMetadata& metadata,
                             const Options& options)
    : metadata_(completed(metadata))
    , tally_(metadata_)
    , db_(createSession(path, metadata_, options))
    , insertSamples_(db_)
    , insertEvent_(db_.prepare(insertSql(sessionTable("events"))))
    , insertParameterSet_(db_.prepare(insertSql(sessionTable("parameter_sets"))))
    , insertMetadata_(db_.prepare(insertMetadataSql())) {}

void SessionWriter::write(std::span<const LoopSample> samples, std::span<const SessionEvent> events,
                          std::span<const ParameterSetRecord> parameterSets) {
    const std::span<const LoopSample> blocks[] = {samples};
    writeRows(blocks, events, parameterSets);
}

void SessionWriter::writeBlocks(std::span<const SampleBlock> sampleBlocks,
                                std::span<const SessionEvent> events,
                                std::span<const ParameterSetRecord> parameterSets) {
    writeRows(sampleBlocks, events, parameterSets);
}

template <class Blocks>
void SessionWriter::writeRows(const Blocks& sampleBlocks, std::span<const SessionEvent> events,
                              std::span<const ParameterSetRecord> parameterSets) {
    if (closed_) {
        throw std::logic_error("SessionWriter::write after close");
    }
    SqliteTransaction transaction(db_);
    try {
        for (const auto& block : sampleBlocks) {
            for (const LoopSample& s : block) {
                insertSamples_.add(s);
            }
        }
        insertSamples_.finish();
        for (const SessionEvent& e : events) {
            insertEvent_.bind(1, e.time_ns);
            insertEvent_.bind(2, static_cast<std::int64_t>(e.period));
            insertEvent_.bind(3, static_cast<std::int64_t>(e.kind));
            insertEvent_.bind(4, std::string_view(e.text));
            insertEvent_.step();
            insertEvent_.reset();
        }
        for (const ParameterSetRecord& p : parameterSets) {
            insertParameterSet_.bind(1, static_cast<std::int64_t>(p.period));
            insertParameterSet_.bind(2, p.time_ns);
            insertParameterSet_.bind(3, static_cast<std::int64_t>(p.version));
            insertParameterSet_.bind(4, std::string_view(p.parameters));
            insertParameterSet_.step();
            insertParameterSet_.reset();
        }
    } catch (...) {
        // A statement that failed mid-step must be reset before the rollback can run.
        insertSamples_.abandon();
        insertEvent_.reset();
        insertParameterSet_.reset();
        throw;
    }
    transaction.commit();
    for (const auto& block : sampleBlocks) {
        for (const LoopSample& s : block) {
            tally_.add(s);
        }
    }
    for (const ParameterSetRecord& p : parameterSets) {
        tally_.add(p);
    }
}

bool SessionWriter::checkpoint() {
    if (closed_) {
        throw std::logic_error("SessionWriter::checkpoint after close");
    }
    return checkpointPassive(db_);
}

void SessionWriter::close(const std::string& ended, const std::string& gait) {
    if (closed_) {
        return;
    }
    closed_ = true;
    {
        SqliteTransaction transaction(db_);
        insertMetadata(insertMetadata_, metadata_key::kSummary,
                       tally_.summary(ended, gait).toJson());
        insertMetadata(insertMetadata_, metadata_key::kEndTimeUtc, nowUtc());
        transaction.commit();
    }
    db_.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    db_.exec("PRAGMA journal_mode=DELETE");
}

std::uint64_t SessionWriter::fileBytes() {
    return static_cast<std::uint64_t>(db_.pragmaInteger("page_count") *
                                      db_.pragmaInteger("page_size"));
}

} // namespace zmp::session
