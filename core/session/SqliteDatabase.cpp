#include "session/SqliteDatabase.h"

#include "session/PercentEncoding.h"

#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

namespace zmp::session {

namespace {

SessionError::Kind kindOf(int code) {
    switch (code & 0xff) { // the primary result code
    case SQLITE_NOTADB:
        return SessionError::Kind::NotASession;
    case SQLITE_CORRUPT:
        return SessionError::Kind::Corrupt;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return SessionError::Kind::Busy;
    default:
        return SessionError::Kind::Io;
    }
}

// Untrusted files: the largest text or blob a session's row may hold. A robot description of a
// few kilobytes fits many times over; a crafted file cannot make us allocate gigabytes.
constexpr int kMaxValueBytes = 64 * 1024 * 1024;

// The file: URI of `path` (sqlite.org/uri.html), percent-encoded so that a name with '?', '#'
// or '%' still names the file.
std::string fileUri(const std::string& path, bool immutable) {
    return "file:" + percentEncodedPath(path) + (immutable ? "?mode=ro&immutable=1" : "?mode=ro");
}

} // namespace

SqliteDatabase::SqliteDatabase(const std::string& path, Mode mode, const std::string& shownAs)
    : path_(shownAs.empty() ? path : shownAs) {
    const bool readOnly = mode == Mode::ReadOnlyUntrusted || mode == Mode::ReadOnlyImmutable;
    // A new file is a SessionWriter's: its connection and statements are used by one thread at a
    // time (the recorder's, after the opening thread has handed it over), so SQLite's own
    // per-connection mutex, taken by every bind and step (6 % of a recording's time), is not
    // needed (SQLITE_OPEN_NOMUTEX: SQLite's multi-thread mode for this connection).
    const int flags = readOnly ? SQLITE_OPEN_READONLY | SQLITE_OPEN_URI
                      : mode == Mode::ReadWrite
                          ? SQLITE_OPEN_READWRITE
                          : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
    // Absolute, so that a relative name cannot be read as a URI's authority.
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    const std::string name =
        readOnly ? fileUri(ec ? path : absolute.string(), mode == Mode::ReadOnlyImmutable) : path;
    const int rc = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
        sqlite3_close(db_);
        db_ = nullptr;
        throw SessionError(SessionError::Kind::Io, path_ + ": cannot open: " + message);
    }
    sqlite3_extended_result_codes(db_, 1);
    if (readOnly) {
        // As SQLite's own advice for files of unknown origin: no triggers or views that could run
        // code from the file's schema, no writable schema, no functions with side effects.
        sqlite3_db_config(db_, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
        sqlite3_db_config(db_, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr);
        sqlite3_db_config(db_, SQLITE_DBCONFIG_ENABLE_TRIGGER, 0, nullptr);
        sqlite3_db_config(db_, SQLITE_DBCONFIG_ENABLE_VIEW, 0, nullptr);
        sqlite3_limit(db_, SQLITE_LIMIT_LENGTH, kMaxValueBytes);
        exec("PRAGMA trusted_schema=OFF");
    }
}

SqliteDatabase::~SqliteDatabase() {
    sqlite3_close(db_);
}

SqliteDatabase::SqliteDatabase(SqliteDatabase&& other) noexcept
    : path_(std::move(other.path_))
    , db_(std::exchange(other.db_, nullptr)) {}

SqliteDatabase& SqliteDatabase::operator=(SqliteDatabase&& other) noexcept {
    if (this != &other) {
        sqlite3_close(db_);
        path_ = std::move(other.path_);
        db_ = std::exchange(other.db_, nullptr);
    }
    return *this;
}

void SqliteDatabase::fail(int code, std::string_view what) const {
    // `what` may be a whole statement: its start says enough.
    constexpr std::size_t kShown = 60;
    std::string message = path_ + ": " + std::string(what.substr(0, kShown)) +
                          (what.size() > kShown ? "...: " : ": ");
    message += db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code);
    throw SessionError(kindOf(code), message);
}

void SqliteDatabase::exec(const char* sql) {
    const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) {
        fail(rc, sql);
    }
}

void SqliteDatabase::rollback() noexcept {
    if (db_ && !sqlite3_get_autocommit(db_)) {
        sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
}

SqliteStatement SqliteDatabase::prepare(std::string_view sql) {
    sqlite3_stmt* statement = nullptr;
    const int rc = sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()),
                                      SQLITE_PREPARE_PERSISTENT, &statement, nullptr);
    if (rc != SQLITE_OK) {
        fail(rc, "preparing " + std::string(sql));
    }
    return SqliteStatement(*this, statement);
}

std::int64_t SqliteDatabase::pragmaInteger(const char* pragma) {
    SqliteStatement statement = prepare(std::string("PRAGMA ") + pragma);
    if (!statement.step() || statement.type(0) != SqliteStatement::Type::Integer) {
        throw SessionError(SessionError::Kind::Corrupt,
                           path_ + ": PRAGMA " + pragma + " gave no number");
    }
    return statement.integer(0);
}

SqliteStatement::SqliteStatement(const SqliteDatabase& database, sqlite3_stmt* statement)
    : database_(&database)
    , statement_(statement) {}

SqliteStatement::~SqliteStatement() {
    sqlite3_finalize(statement_);
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : database_(other.database_)
    , statement_(std::exchange(other.statement_, nullptr)) {}

bool SqliteStatement::step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) {
        return true;
    }
    if (rc == SQLITE_DONE) {
        return false;
    }
    database_->fail(rc, sqlite3_sql(statement_));
}

void SqliteStatement::reset() {
    sqlite3_reset(statement_);
}

void SqliteStatement::bind(int index, std::int64_t value) {
    sqlite3_bind_int64(statement_, index, value);
}

void SqliteStatement::bind(int index, double value) {
    if (std::isnan(value)) {
        sqlite3_bind_null(statement_, index);
    } else {
        sqlite3_bind_double(statement_, index, value);
    }
}

void SqliteStatement::bind(int index, std::string_view text) {
    sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()),
                      SQLITE_TRANSIENT);
}

SqliteStatement::Type SqliteStatement::type(int column) const {
    switch (sqlite3_column_type(statement_, column)) {
    case SQLITE_INTEGER:
        return Type::Integer;
    case SQLITE_FLOAT:
        return Type::Real;
    case SQLITE_TEXT:
        return Type::Text;
    case SQLITE_BLOB:
        return Type::Blob;
    default:
        return Type::Null;
    }
}

std::int64_t SqliteStatement::integer(int column) const {
    return sqlite3_column_int64(statement_, column);
}

double SqliteStatement::real(int column) const {
    if (sqlite3_column_type(statement_, column) == SQLITE_NULL) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return sqlite3_column_double(statement_, column);
}

std::string SqliteStatement::text(int column) const {
    const auto* bytes = sqlite3_column_text(statement_, column);
    const int size = sqlite3_column_bytes(statement_, column);
    return bytes ? std::string(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(size))
                 : std::string();
}

SqliteTransaction::SqliteTransaction(SqliteDatabase& database)
    : database_(database) {
    // IMMEDIATE takes the write lock now, so that a busy file fails here and not mid-batch.
    database_.exec("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction() {
    if (!done_) {
        database_.rollback();
    }
}

void SqliteTransaction::commit() {
    database_.exec("COMMIT");
    done_ = true;
}

} // namespace zmp::session
