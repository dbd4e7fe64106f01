#pragma once

#include "session/SessionError.h"

#include <cstdint>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace zmp::session {

class SqliteStatement;

/// One connection to an SQLite file through Debian's sqlite3 C API, owned (RAII, move-only).
/// Every failure is thrown as a SessionError whose kind follows SQLite's result code and whose
/// message names the file. Used by one thread at a time: a Create connection is opened without
/// SQLite's connection mutex (SQLITE_OPEN_NOMUTEX), so two threads using it at once would race.
class SqliteDatabase {
public:
    enum class Mode {
        ReadOnlyUntrusted, ///< an existing file from anywhere: read-only, defensive, no triggers
        /// The same, for a file that nothing can change while it is read (SQLite's immutable=1):
        /// no locks, no -wal or -shm looked for or created beside it; only what the file holds.
        ReadOnlyImmutable,
        Create,    ///< a new file (or an existing one to be replaced), read-write, no mutex
        ReadWrite, ///< an existing file, read-write (never created)
    };

    /// Opens `path`; messages name it as `shownAs` when given (a copy read in its place).
    SqliteDatabase(const std::string& path, Mode mode, const std::string& shownAs = {});
    ~SqliteDatabase();
    SqliteDatabase(SqliteDatabase&& other) noexcept;
    SqliteDatabase& operator=(SqliteDatabase&& other) noexcept;
    SqliteDatabase(const SqliteDatabase&) = delete;
    SqliteDatabase& operator=(const SqliteDatabase&) = delete;

    /// Runs SQL that returns no rows (one or more statements).
    void exec(const char* sql);
    /// A prepared statement; it must not outlive this connection.
    SqliteStatement prepare(std::string_view sql);
    /// The integer a pragma returns ("user_version" -> PRAGMA user_version).
    std::int64_t pragmaInteger(const char* pragma);

    /// The file as messages name it.
    const std::string& path() const { return path_; }

    /// Rolls back the transaction in progress, if any; never throws (for unwinding).
    void rollback() noexcept;

    /// Throws the SessionError for SQLite result `code` in this connection, saying `what` failed.
    [[noreturn]] void fail(int code, std::string_view what) const;

private:
    std::string path_;
    sqlite3* db_ = nullptr;
};

/// A prepared statement (RAII, move-only). Parameter and column indexes are SQLite's: binds
/// count from 1, columns from 0.
class SqliteStatement {
public:
    SqliteStatement(const SqliteDatabase& database, sqlite3_stmt* statement);
    ~SqliteStatement();
    SqliteStatement(SqliteStatement&& other) noexcept;
    SqliteStatement& operator=(SqliteStatement&& other) = delete;
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    /// Steps once: true when a row is ready, false when the statement is done.
    bool step();
    /// Resets for another run. The bindings stay until bound again (sqlite3_clear_bindings is not
    /// called: it costs a pass over every parameter, and every caller binds each parameter
    /// before each step).
    void reset();

    void bind(int index, std::int64_t value);
    /// NaN is stored as NULL (SQLite has no NaN) and read back as NaN by real().
    void bind(int index, double value);
    void bind(int index, std::string_view text);

    enum class Type { Integer, Real, Text, Blob, Null };
    Type type(int column) const;
    std::int64_t integer(int column) const;
    double real(int column) const; ///< NULL reads as NaN
    std::string text(int column) const;

private:
    const SqliteDatabase* database_;
    sqlite3_stmt* statement_;
};

/// BEGIN IMMEDIATE on construction; commit() commits; rolled back if destroyed before commit().
class SqliteTransaction {
public:
    explicit SqliteTransaction(SqliteDatabase& database);
    ~SqliteTransaction();
    SqliteTransaction(const SqliteTransaction&) = delete;
    SqliteTransaction& operator=(const SqliteTransaction&) = delete;

    void commit();

private:
    SqliteDatabase& database_;
    bool done_ = false;
};

} // namespace zmp::session
