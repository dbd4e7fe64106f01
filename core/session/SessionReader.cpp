#include "session/SessionReader.h"

#include "session/SessionSchema.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace zmp::session {

namespace {

using Kind = SessionError::Kind;

[[noreturn]] void refuse(Kind kind, const std::string& path, const std::string& why) {
    throw SessionError(kind, path + ": " + why);
}

std::uint32_t bigEndian(const unsigned char* p, int bytes) {
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) {
        v = (v << 8) | p[i];
    }
    return v;
}

std::string hex(std::int64_t v) {
    std::array<char, 24> text{};
    std::snprintf(text.data(), text.size(), "0x%08llx",
                  static_cast<unsigned long long>(static_cast<std::uint32_t>(v)));
    return text.data();
}

// What the file's header and the files beside it say, before SQLite sees it.
struct FileFacts {
    bool walMode = false;      ///< the header's read/write versions are 2: a WAL-mode file
    bool logPresent = false;   ///< a non-empty -wal beside it
    bool indexPresent = false; ///< a -shm beside it
};

// Before SQLite sees the file: a clear message for what is not a file, not SQLite, or shorter
// than its own header says (a copy cut short). The header layout is SQLite's file format
// (sqlite.org/fileformat.html, section 1.3).
FileFacts checkFile(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        refuse(Kind::Io, path, "no such file");
    }
    if (!std::filesystem::is_regular_file(status)) {
        refuse(Kind::Io, path, "not a regular file");
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    std::ifstream in(path, std::ios::binary);
    if (ec || !in) {
        refuse(Kind::Io, path, "cannot be read");
    }
    if (size == 0) {
        refuse(Kind::NotASession, path, "not a ZMP Console session: the file is empty");
    }
    std::array<unsigned char, 100> header{};
    in.read(reinterpret_cast<char*>(header.data()), header.size());
    static constexpr char kMagic[] = "SQLite format 3";
    if (in.gcount() < 16 || !std::equal(kMagic, kMagic + 16, header.begin())) {
        refuse(Kind::NotASession, path, "not a ZMP Console session: not an SQLite database");
    }
    if (in.gcount() < static_cast<std::streamsize>(header.size())) {
        refuse(Kind::Corrupt, path, "truncated: shorter than an SQLite header");
    }
    const std::uint32_t rawPageSize = bigEndian(&header[16], 2);
    const std::uint64_t pageSize = rawPageSize == 1 ? 65536 : rawPageSize;
    const std::uint32_t changeCounter = bigEndian(&header[24], 4);
    const std::uint64_t pageCount = bigEndian(&header[28], 4);
    const std::uint32_t validFor = bigEndian(&header[92], 4);
    if (pageSize < 512 || (pageSize & (pageSize - 1)) != 0) {
        refuse(Kind::Corrupt, path, "damaged: invalid page size in the header");
    }
    FileFacts facts;
    facts.walMode = header[18] == 2 && header[19] == 2;
    const std::uintmax_t logSize = std::filesystem::file_size(path + "-wal", ec);
    facts.logPresent = !ec && logSize > 0;
    facts.indexPresent = std::filesystem::exists(path + "-shm", ec);
    // With a write-ahead log beside it (a session being recorded, or one whose recorder
    // crashed) the log holds the newest pages and a checkpoint may be growing the file: SQLite
    // and quick_check judge that case. Otherwise the header's page count is the file's length
    // (when its version-valid-for matches).
    if (facts.walMode && facts.logPresent) {
        return facts;
    }
    if (pageCount != 0 && changeCounter == validFor && size < pageCount * pageSize) {
        refuse(Kind::Corrupt, path,
               "truncated: " + std::to_string(size) + " bytes of the " +
                   std::to_string(pageCount * pageSize) + " its header announces");
    }
    if (size % pageSize != 0) {
        refuse(Kind::Corrupt, path,
               "truncated: " + std::to_string(size) + " bytes is not a whole number of " +
                   std::to_string(pageSize) + "-byte pages");
    }
    return facts;
}

std::string fileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

[[noreturn]] void invalidRow(const std::string& path, const char* table, std::int64_t seq,
                             const std::string& column, const std::string& why) {
    refuse(Kind::InvalidValue, path,
           std::string(table) + " row " + std::to_string(seq) + ": " + column + " " + why);
}

std::int64_t checkedInteger(const SqliteStatement& row, int column, const std::string& path,
                            const char* table, const std::string& name, std::int64_t min,
                            std::int64_t max) {
    const std::int64_t seq = row.integer(0);
    if (row.type(column) != SqliteStatement::Type::Integer) {
        invalidRow(path, table, seq, name, "is not an integer");
    }
    const std::int64_t v = row.integer(column);
    if (v < min || v > max) {
        invalidRow(path, table, seq, name,
                   "= " + std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
                       std::to_string(max) + "]");
    }
    return v;
}

LoopSample readSample(const SqliteStatement& row, const std::string& path,
                      std::span<const SampleColumn> columns) {
    LoopSample s;
    int column = 1; // column 0 is seq
    for (const SampleColumn& c : columns) {
        if (c.integer) {
            c.setInteger(s, checkedInteger(row, column, path, "samples", c.name, c.min, c.max));
        } else {
            const auto type = row.type(column);
            if (type != SqliteStatement::Type::Real && type != SqliteStatement::Type::Integer &&
                type != SqliteStatement::Type::Null) {
                invalidRow(path, "samples", row.integer(0), c.name, "is not a number");
            }
            c.setReal(s, row.real(column));
        }
        ++column;
    }
    return s;
}

SessionEvent readEvent(const SqliteStatement& row, const std::string& path) {
    constexpr std::int64_t kAny = std::numeric_limits<std::int64_t>::max();
    SessionEvent e;
    e.time_ns = checkedInteger(row, 1, path, "events", "time_ns", -kAny - 1, kAny);
    e.period =
        static_cast<std::uint64_t>(checkedInteger(row, 2, path, "events", "period", 0, kAny));
    e.kind = static_cast<SessionEvent::Kind>(checkedInteger(
        row, 3, path, "events", "kind", 0, static_cast<std::int64_t>(SessionEvent::Kind::System)));
    if (row.type(4) != SqliteStatement::Type::Text) {
        invalidRow(path, "events", row.integer(0), "text", "is not text");
    }
    e.text = row.text(4);
    return e;
}

// origin + seconds, in integer nanoseconds (a double cannot hold a monotonic time in ns to the
// nanosecond), saturated to the 64-bit range.
std::int64_t offsetNs(std::int64_t origin_ns, double seconds) {
    constexpr auto top = std::numeric_limits<std::int64_t>::max();
    constexpr auto bottom = std::numeric_limits<std::int64_t>::min();
    const double ns = seconds * 1e9;
    if (ns >= 9.2e18) {
        return top;
    }
    if (ns <= -9.2e18) {
        return bottom;
    }
    const std::int64_t offset = std::llround(ns);
    if (offset > 0 && origin_ns > top - offset) {
        return top;
    }
    if (offset < 0 && origin_ns < bottom - offset) {
        return bottom;
    }
    return origin_ns + offset;
}

std::int64_t periodBound(std::uint64_t period) {
    constexpr auto top = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    return static_cast<std::int64_t>(period > top ? top : period);
}

} // namespace

SampleRange SampleRange::time(double from_s, double to_s) {
    if (!std::isfinite(from_s) || !std::isfinite(to_s) || from_s > to_s) {
        throw std::invalid_argument("a time range needs finite ends, from <= to");
    }
    SampleRange r;
    r.kind = Kind::Time;
    r.from_s = from_s;
    r.to_s = to_s;
    return r;
}

SampleRange SampleRange::periods(std::uint64_t first, std::uint64_t last) {
    if (first > last) {
        throw std::invalid_argument("a period range needs first <= last");
    }
    SampleRange r;
    r.kind = Kind::Periods;
    r.firstPeriod = first;
    r.lastPeriod = last;
    return r;
}

SessionReader::SessionReader(const std::string& path, Depth depth)
    : db_(open(path)) {
    checkIdentity();
    if (depth == Depth::Full) {
        checkIntegrity();
    }
    checkTables(depth);
    readMetadata();
    if (depth == Depth::Full) {
        readTimeOrigin();
    }
    noteWarnings();
}

std::optional<RecordingSummary> SessionReader::recordingSummary() const {
    const auto it = metadata_.values.find(metadata_key::kSummary);
    if (it == metadata_.values.end()) {
        return std::nullopt;
    }
    return RecordingSummary::fromJson(it->second, path());
}

SqliteDatabase SessionReader::open(const std::string& path) {
    const FileFacts facts = checkFile(path);
    if (facts.walMode && !facts.logPresent) {
        // A recording that did not close, without its log: SQLite would create an empty one
        // beside it (or fail in a read-only folder). What the file holds cannot change (a
        // writer needs the log): read just that, and leave the folder as it is.
        logMissing_ = true;
        return SqliteDatabase(path, SqliteDatabase::Mode::ReadOnlyImmutable);
    }
    SqliteDatabase db(path, SqliteDatabase::Mode::ReadOnlyUntrusted);
    if (!facts.walMode || facts.indexPresent) {
        return db;
    }
    try {
        db.pragmaInteger("application_id"); // the first read opens the log and its index
        return db;
    } catch (const SessionError& e) {
        if (e.kind() != Kind::Io && e.kind() != Kind::Busy) {
            throw;
        }
    }
    // A log without its -shm index that SQLite may not create (a read-only folder): read a
    // private copy of the two files, which is what the folder holds.
    copy_.emplace(path);
    return SqliteDatabase(copy_->path(), SqliteDatabase::Mode::ReadOnlyUntrusted, path);
}

void SessionReader::checkIdentity() {
    const std::int64_t applicationId = db_.pragmaInteger("application_id");
    if (applicationId == 0 && logMissing_) {
        // The file was created in WAL mode and never checkpointed (a recording of schema 1,
        // killed): everything it recorded, even its identity, is in the missing log.
        refuse(Kind::Corrupt, path(),
               "a recording that did not close, and its write-ahead log " + fileName(path()) +
                   "-wal is missing: everything it recorded is in that log; put " +
                   fileName(path()) + "-wal back beside " + fileName(path()) + " to read it");
    }
    if (applicationId != kApplicationId) {
        refuse(Kind::NotASession, path(),
               "not a ZMP Console session: an SQLite database of another application "
               "(application_id " +
                   hex(applicationId) + ", a session has " + hex(kApplicationId) + ")");
    }
    const std::int64_t version = db_.pragmaInteger("user_version");
    if (version > kSchemaVersion) {
        refuse(Kind::NewerSchema, path(),
               "a session of schema version " + std::to_string(version) +
                   ", newer than this program reads (up to " + std::to_string(kSchemaVersion) +
                   "); open it with a newer ZMP Console");
    }
    if (version < kOldestSchemaVersion) {
        refuse(Kind::NotASession, path(),
               "not a ZMP Console session: schema version " + std::to_string(version));
    }
    schemaVersion_ = static_cast<int>(version);
}

void SessionReader::checkIntegrity() {
    SqliteStatement check = db_.prepare("PRAGMA quick_check(1)");
    if (!check.step() || check.type(0) != SqliteStatement::Type::Text) {
        refuse(Kind::Corrupt, path(), "damaged: the integrity check gave no answer");
    }
    std::string verdict = check.text(0);
    if (verdict != "ok") {
        // SQLite prefixes its findings with "*** in database main ***\n": keep the finding.
        const auto newline = verdict.find('\n');
        if (verdict.starts_with("***") && newline != std::string::npos) {
            verdict.erase(0, newline + 1);
        }
        refuse(Kind::Corrupt, path(), "damaged (truncated or overwritten): " + verdict);
    }
}

void SessionReader::checkTables(Depth depth) {
    SqliteStatement kind = db_.prepare("SELECT type FROM sqlite_schema WHERE name = ?");
    SqliteStatement columns = db_.prepare("SELECT name, type FROM pragma_table_info(?)");
    for (const TableShape& table : sessionTables(schemaVersion_)) {
        if (depth == Depth::Metadata && table.name != "metadata") {
            continue; // what a listing reads; a reader of the samples checks them all
        }
        kind.bind(1, std::string_view(table.name));
        if (!kind.step() || kind.text(0) != "table") {
            refuse(Kind::NotASession, path(),
                   "not a ZMP Console session of schema " + std::to_string(schemaVersion_) +
                       ": no table '" + table.name + "'");
        }
        kind.reset();
        columns.bind(1, std::string_view(table.name));
        std::size_t i = 0;
        while (columns.step()) {
            const std::string name = columns.text(0);
            const std::string type = columns.text(1);
            if (i >= table.columns.size()) {
                refuse(Kind::NotASession, path(),
                       "table '" + table.name + "' has an unexpected column '" + name + "'");
            }
            const ColumnShape& expected = table.columns[i];
            if (name != expected.name || type != expected.type) {
                refuse(Kind::NotASession, path(),
                       "table '" + table.name + "' column " + std::to_string(i + 1) + " is '" +
                           name + " " + type + "', a session has '" + expected.name + " " +
                           expected.type + "'");
            }
            ++i;
        }
        columns.reset();
        if (i != table.columns.size()) {
            refuse(Kind::NotASession, path(),
                   "table '" + table.name + "' lacks column '" + table.columns[i].name + "'");
        }
    }
}

void SessionReader::noteWarnings() {
    if (logMissing_) {
        warnings_.push_back(path() + ": its write-ahead log " + fileName(path()) +
                            "-wal is missing: the recording did not close, and what it recorded "
                            "after its last checkpoint is lost; put " +
                            fileName(path()) + "-wal back beside it to read everything");
    } else if (!closed()) {
        warnings_.push_back(path() +
                            ": the recording did not close (it is still being recorded, or its "
                            "recorder stopped without closing it): what it committed is here");
    }
}

bool SessionReader::closed() const {
    return metadata_.values.count(metadata_key::kEndTimeUtc) != 0;
}

void SessionReader::readMetadata() {
    SqliteStatement rows = db_.prepare("SELECT key, value FROM metadata ORDER BY key");
    while (rows.step()) {
        if (rows.type(0) != SqliteStatement::Type::Text ||
            rows.type(1) != SqliteStatement::Type::Text) {
            refuse(Kind::InvalidValue, path(), "metadata: a key or value is not text");
        }
        const std::string key = rows.text(0);
        std::string value = rows.text(1);
        if (key == metadata_key::kSoftwareVersion) {
            metadata_.softwareVersion = std::move(value);
        } else if (key == metadata_key::kStartTimeUtc) {
            metadata_.startTimeUtc = std::move(value);
        } else if (key == metadata_key::kRobotId) {
            metadata_.robotId = std::move(value);
        } else {
            metadata_.values.emplace(key, std::move(value));
        }
    }
}

void SessionReader::readTimeOrigin() {
    SqliteStatement origin = db_.prepare("SELECT min(t) FROM (SELECT min(arrival_ns) AS t FROM "
                                         "samples UNION ALL SELECT min(time_ns) FROM events)");
    if (origin.step() && origin.type(0) == SqliteStatement::Type::Integer) {
        timeOrigin_ns_ = origin.integer(0);
    }
}

SessionSummary SessionReader::summary() {
    SessionSummary s;
    SqliteStatement samples = db_.prepare(
        "SELECT count(*), min(period), max(period), min(arrival_ns), max(arrival_ns) FROM samples");
    samples.step();
    s.samples = static_cast<std::uint64_t>(samples.integer(0));
    if (s.samples > 0) {
        s.firstPeriod = static_cast<std::uint64_t>(samples.integer(1));
        s.lastPeriod = static_cast<std::uint64_t>(samples.integer(2));
        s.duration_s = static_cast<double>(samples.integer(4) - samples.integer(3)) / 1e9;
    }
    SqliteStatement events = db_.prepare("SELECT count(*) FROM events");
    events.step();
    s.events = static_cast<std::uint64_t>(events.integer(0));
    // The walking states of PerformanceIndexes' isWalkingState.
    SqliteStatement steps =
        db_.prepare("SELECT count(DISTINCT step) FROM samples WHERE state IN (" +
                    std::to_string(static_cast<int>(LoopState::Walking)) + ", " +
                    std::to_string(static_cast<int>(LoopState::Stopping)) + ")");
    steps.step();
    s.steps = static_cast<std::uint64_t>(steps.integer(0));
    return s;
}

void SessionReader::forEachSample(const SampleRange& range,
                                  const std::function<void(const LoopSample&)>& f) {
    std::string sql =
        "SELECT " + columnList(sessionTable("samples", schemaVersion_), true) + " FROM samples";
    std::int64_t from = 0;
    std::int64_t to = 0;
    switch (range.kind) {
    case SampleRange::Kind::All:
        break;
    case SampleRange::Kind::Time:
        sql += " WHERE arrival_ns BETWEEN ?1 AND ?2";
        from = offsetNs(timeOrigin_ns_, range.from_s);
        to = offsetNs(timeOrigin_ns_, range.to_s);
        break;
    case SampleRange::Kind::Periods:
        sql += " WHERE period BETWEEN ?1 AND ?2";
        from = periodBound(range.firstPeriod);
        to = periodBound(range.lastPeriod);
        break;
    }
    sql += " ORDER BY seq";
    SqliteStatement rows = db_.prepare(sql);
    if (range.kind != SampleRange::Kind::All) {
        rows.bind(1, from);
        rows.bind(2, to);
    }
    const auto columns = sampleColumns(schemaVersion_);
    while (rows.step()) {
        f(readSample(rows, path(), columns));
    }
}

std::vector<LoopSample> SessionReader::samples(const SampleRange& range) {
    std::vector<LoopSample> all;
    forEachSample(range, [&all](const LoopSample& s) { all.push_back(s); });
    return all;
}

void SessionReader::forEachEvent(const std::function<void(const SessionEvent&)>& f) {
    SqliteStatement rows = db_.prepare("SELECT " + columnList(sessionTable("events"), true) +
                                       " FROM events ORDER BY seq");
    while (rows.step()) {
        f(readEvent(rows, path()));
    }
}

namespace {

KeyedSample keyedSample(const SqliteStatement& rows, const std::string& path,
                        std::span<const SampleColumn> columns) {
    KeyedSample k;
    k.key.seq = rows.integer(0);
    k.sample = readSample(rows, path, columns);
    k.key.arrival_ns = k.sample.arrival_ns;
    return k;
}

std::int64_t limitOf(std::size_t limit) {
    constexpr auto top = static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max());
    return static_cast<std::int64_t>(std::min(limit, top));
}

// Binds the page's size as ?3 and reads its rows.
std::vector<KeyedSample> readPage(SqliteStatement& rows, const std::string& path, int schemaVersion,
                                  std::size_t limit) {
    rows.bind(3, limitOf(limit));
    const auto columns = sampleColumns(schemaVersion);
    std::vector<KeyedSample> page;
    page.reserve(std::min<std::size_t>(limit, 4096));
    while (rows.step()) {
        page.push_back(keyedSample(rows, path, columns));
    }
    return page;
}

} // namespace

std::vector<KeyedSample> SessionReader::samplesAfter(std::optional<SampleKey> after,
                                                     std::size_t limit) {
    // The range on the arrival index; the tie on equal arrival by seq, the index's own order.
    const std::string sql =
        "SELECT " + columnList(sessionTable("samples", schemaVersion_), true) + " FROM samples" +
        (after ? " WHERE arrival_ns >= ?1 AND (arrival_ns > ?1 OR seq > ?2)" : "") +
        " ORDER BY arrival_ns, seq LIMIT ?3";
    SqliteStatement rows = db_.prepare(sql);
    if (after) {
        rows.bind(1, after->arrival_ns);
        rows.bind(2, after->seq);
    }
    return readPage(rows, path(), schemaVersion_, limit);
}

std::vector<KeyedSample> SessionReader::samplesBefore(SampleKey before, std::size_t limit) {
    SqliteStatement rows =
        db_.prepare("SELECT " + columnList(sessionTable("samples", schemaVersion_), true) +
                    " FROM samples WHERE arrival_ns <= ?1 AND (arrival_ns < ?1 OR seq < ?2)"
                    " ORDER BY arrival_ns DESC, seq DESC LIMIT ?3");
    rows.bind(1, before.arrival_ns);
    rows.bind(2, before.seq);
    std::vector<KeyedSample> page = readPage(rows, path(), schemaVersion_, limit);
    std::reverse(page.begin(), page.end());
    return page;
}

std::optional<KeyedSample> SessionReader::sampleAtOrBefore(std::int64_t arrival_ns) {
    SqliteStatement rows = db_.prepare(
        "SELECT " + columnList(sessionTable("samples", schemaVersion_), true) +
        " FROM samples WHERE arrival_ns <= ?1 ORDER BY arrival_ns DESC, seq DESC LIMIT 1");
    rows.bind(1, arrival_ns);
    if (!rows.step()) {
        return std::nullopt;
    }
    return keyedSample(rows, path(), sampleColumns(schemaVersion_));
}

std::optional<std::pair<SampleKey, SampleKey>> SessionReader::sampleSpan() {
    const auto key = [this](const char* order) -> std::optional<SampleKey> {
        SqliteStatement rows = db_.prepare(std::string("SELECT arrival_ns, seq FROM samples "
                                                       "ORDER BY arrival_ns ") +
                                           order + ", seq " + order + " LIMIT 1");
        if (!rows.step()) {
            return std::nullopt;
        }
        return SampleKey{rows.integer(0), rows.integer(1)};
    };
    const auto first = key("ASC");
    const auto last = key("DESC");
    if (!first || !last) {
        return std::nullopt;
    }
    return std::pair{*first, *last};
}

std::vector<StepStart> SessionReader::stepStarts() {
    // The walking states of PerformanceIndexes' isWalkingState.
    SqliteStatement rows = db_.prepare(
        "SELECT arrival_ns, step, seq FROM samples WHERE state IN (" +
        std::to_string(static_cast<int>(LoopState::Walking)) + ", " +
        std::to_string(static_cast<int>(LoopState::Stopping)) + ") ORDER BY arrival_ns, seq");
    std::vector<StepStart> starts;
    std::optional<std::int64_t> previous;
    while (rows.step()) {
        const std::int64_t step = rows.integer(1);
        if (!previous || step != *previous) {
            if (step < std::numeric_limits<int>::min() || step > std::numeric_limits<int>::max()) {
                invalidRow(path(), "samples", rows.integer(2), "step", "is out of range");
            }
            starts.push_back({rows.integer(0), static_cast<int>(step)});
        }
        previous = step;
    }
    return starts;
}

std::vector<ParameterSetRecord> SessionReader::parameterSets() {
    std::vector<ParameterSetRecord> all;
    if (schemaVersion_ < 2) {
        return all;
    }
    constexpr std::int64_t kAny = std::numeric_limits<std::int64_t>::max();
    SqliteStatement rows =
        db_.prepare("SELECT " + columnList(sessionTable("parameter_sets"), true) +
                    " FROM parameter_sets ORDER BY seq");
    while (rows.step()) {
        ParameterSetRecord p;
        p.period = static_cast<std::uint64_t>(
            checkedInteger(rows, 1, path(), "parameter_sets", "period", 0, kAny));
        p.time_ns = checkedInteger(rows, 2, path(), "parameter_sets", "time_ns", -kAny - 1, kAny);
        p.version = static_cast<std::uint32_t>(
            checkedInteger(rows, 3, path(), "parameter_sets", "version", 0,
                           std::numeric_limits<std::uint32_t>::max()));
        if (rows.type(4) != SqliteStatement::Type::Text) {
            invalidRow(path(), "parameter_sets", rows.integer(0), "parameters", "is not text");
        }
        p.parameters = rows.text(4);
        all.push_back(std::move(p));
    }
    return all;
}

std::vector<SessionMarker> SessionReader::markers() {
    std::vector<SessionMarker> all;
    if (schemaVersion_ < 2) {
        return all;
    }
    SqliteStatement rows = db_.prepare("SELECT " + columnList(sessionTable("markers"), true) +
                                       " FROM markers ORDER BY time_s, seq");
    while (rows.step()) {
        SessionMarker m;
        const auto type = rows.type(1);
        if (type != SqliteStatement::Type::Real && type != SqliteStatement::Type::Integer) {
            invalidRow(path(), "markers", rows.integer(0), "time_s", "is not a number");
        }
        m.time_s = rows.real(1);
        if (rows.type(2) != SqliteStatement::Type::Text ||
            rows.type(3) != SqliteStatement::Type::Text) {
            invalidRow(path(), "markers", rows.integer(0), "text or added_utc", "is not text");
        }
        m.text = rows.text(2);
        m.addedUtc = rows.text(3);
        all.push_back(std::move(m));
    }
    return all;
}

std::string SessionReader::limitations() const {
    if (schemaVersion_ >= 2) {
        return {};
    }
    return "a session of schema " + std::to_string(schemaVersion_) +
           ": it has no raw force counts, no servo flag and no parameter sets, so it cannot be "
           "re-run; it has no markers, and is read-only (notes and markers cannot be added)";
}

std::vector<SessionEvent> SessionReader::events() {
    std::vector<SessionEvent> all;
    forEachEvent([&all](const SessionEvent& e) { all.push_back(e); });
    return all;
}

} // namespace zmp::session
