#pragma once

#include "session/LoopSample.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace zmp::session {

/// The session file's schema version (PRAGMA user_version). Raise it with every change of the
/// tables below, and say in docs/session-format.md what changed; readers refuse newer files and
/// read older ones (kOldestSchemaVersion on) with the tables and columns those had.
inline constexpr int kSchemaVersion = 3;
inline constexpr int kOldestSchemaVersion = 1;
/// The schema that added the CoM's error per sample (com_error_m, delta_com_error_m).
inline constexpr int kComErrorSchemaVersion = 3;

/// PRAGMA application_id of a session file: "ZMPS" in ASCII. Tells our files from any other
/// SQLite database at the first read.
inline constexpr std::int32_t kApplicationId = 0x5A4D5053;

/// One column of the samples table: a LoopSample field, in SI units, its name ending in its unit.
/// Integer columns are stored as SQLite INTEGER (NOT NULL, checked against [min, max] when read
/// back); real ones as REAL, NULL standing for NaN.
struct SampleColumn {
    std::string name;        ///< e.g. "x_zmp_m"
    std::string unit;        ///< "m", "rad", "N", "s", "ns" or "" for counts and codes
    std::string description; ///< for docs and --help
    bool integer = false;
    std::int64_t min = 0; ///< integer columns: the smallest value the field holds
    std::int64_t max = 0; ///< integer columns: the largest value the field holds
    std::int64_t (*getInteger)(const LoopSample&) = nullptr;
    void (*setInteger)(LoopSample&, std::int64_t) = nullptr;
    double (*getReal)(const LoopSample&) = nullptr;
    void (*setReal)(LoopSample&, double) = nullptr;
    int sinceVersion = 1; ///< the schema version that added the column
};

/// Every field of a LoopSample, in the samples table's column order (after its `seq` key).
std::span<const SampleColumn> sampleColumns();
/// The columns a file of schema `version` has, in its order.
std::span<const SampleColumn> sampleColumns(int version);

/// A column of a table as SQLite's PRAGMA table_info reports it.
struct ColumnShape {
    std::string name;
    std::string type;        ///< INTEGER, REAL or TEXT
    std::string constraints; ///< as written in CREATE TABLE, e.g. "PRIMARY KEY NOT NULL"
};

/// One table of a session file and its columns, in order.
struct TableShape {
    std::string name;
    std::vector<ColumnShape> columns;
};

/// The tables of a session file of kSchemaVersion: metadata, samples, events, parameter_sets,
/// markers.
std::span<const TableShape> sessionTables();
const TableShape& sessionTable(const std::string& name);
/// The tables of a file of schema `version` (kOldestSchemaVersion..kSchemaVersion).
std::span<const TableShape> sessionTables(int version);
const TableShape& sessionTable(const std::string& name, int version);

/// CREATE TABLE and CREATE INDEX statements of the whole schema, for a new file.
std::string schemaSql();

/// "?, ?, ..., ?" for n parameters.
std::string placeholders(std::size_t n);
/// The column names of `table` joined by commas, in order, optionally without its first (key).
std::string columnList(const TableShape& table, bool withKey);

} // namespace zmp::session
