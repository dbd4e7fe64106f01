#pragma once

#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/RecordingSummary.h"
#include "session/SessionCopy.h"
#include "session/SessionEvent.h"
#include "session/SessionMarker.h"
#include "session/SessionMetadata.h"
#include "session/SqliteDatabase.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace zmp::session {

/// Which samples to read: all, those of a session-time interval, or of a period interval (both
/// ends included). Session time is seconds since timeOrigin_ns().
struct SampleRange {
    enum class Kind { All, Time, Periods };
    Kind kind = Kind::All;
    double from_s = 0;
    double to_s = 0;
    std::uint64_t firstPeriod = 0;
    std::uint64_t lastPeriod = 0;

    static SampleRange all() { return {}; }
    static SampleRange time(double from_s, double to_s);
    static SampleRange periods(std::uint64_t first, std::uint64_t last);
};

/// Where a sample is in time order: its arrival, then its recording order (ties of arrival
/// time are possible). Replay's cursor pages through a session by this key.
struct SampleKey {
    std::int64_t arrival_ns = 0;
    std::int64_t seq = 0;
    bool operator==(const SampleKey&) const = default;
};

/// A sample and its key.
struct KeyedSample {
    SampleKey key;
    LoopSample sample;
};

/// A step's beginning as the timeline marks it: the first walking sample of a step number.
struct StepStart {
    std::int64_t arrival_ns = 0;
    int step = 0;
};

/// A session in numbers, for `zmpctl session info` and the GUI's replay header.
struct SessionSummary {
    std::uint64_t samples = 0;
    std::uint64_t events = 0;
    std::uint64_t firstPeriod = 0; ///< 0 when there are no samples
    std::uint64_t lastPeriod = 0;
    double duration_s = 0; ///< from the first sample's arrival to the last one's
    /// Distinct step numbers among the walking samples (isWalkingState).
    std::uint64_t steps = 0;
};

/// Reads a session file, treating it as untrusted input: opened read-only and defensively
/// (trusted_schema off, no triggers or views), checked before use (SQLite header and size,
/// application id, schema version, quick_check, every table's shape) and every value checked
/// as it is read. All failures are SessionErrors with a message that names the file and what is
/// wrong with it. A recording that did not close is read as far as it goes: with its `-wal`
/// beside it (also in a read-only folder without its `-shm`, through a private copy), or
/// without it up to its last checkpoint, which warnings() then says.
class SessionReader {
public:
    /// How much is checked at opening: everything (the default), or, to list many files
    /// quickly, the file, its identity and version, and its metadata table (not the integrity
    /// check, which reads every page, nor the other tables' shapes): enough for metadata().
    enum class Depth { Full, Metadata };

    explicit SessionReader(const std::string& path, Depth depth = Depth::Full);

    const std::string& path() const { return db_.path(); }
    /// Whether the recording was closed properly (end_time_utc written).
    bool closed() const;
    /// The summary written when the recording closed; none after a crash or in schema 1 files.
    /// Throws SessionError (InvalidValue) when the file's summary is not one.
    std::optional<RecordingSummary> recordingSummary() const;
    /// What the reader could read but the user should know: a missing write-ahead log, a
    /// recording that did not close. Each names the file.
    const std::vector<std::string>& warnings() const { return warnings_; }
    int schemaVersion() const { return schemaVersion_; }
    const SessionMetadata& metadata() const { return metadata_; }
    /// The earliest monotonic time in the file (first sample's arrival or first event), the
    /// origin of session time (t_s in exports); 0 for a session with no rows.
    std::int64_t timeOrigin_ns() const { return timeOrigin_ns_; }

    SessionSummary summary();

    /// The samples of `range` in recording order.
    std::vector<LoopSample> samples(const SampleRange& range = SampleRange::all());
    /// The same, one at a time, without holding them all in memory.
    void forEachSample(const SampleRange& range, const std::function<void(const LoopSample&)>& f);

    /// Time-ordered pages, for a cursor with bounded memory (each a query on the arrival-time
    /// index, not a scan): at most `limit` samples after `after` (from the first one when
    /// none), in time order.
    std::vector<KeyedSample> samplesAfter(std::optional<SampleKey> after, std::size_t limit);
    /// At most `limit` samples before `before`, in time order (the nearest last).
    std::vector<KeyedSample> samplesBefore(SampleKey before, std::size_t limit);
    /// The last sample that arrived at or before `arrival_ns`; none when it is before the first.
    std::optional<KeyedSample> sampleAtOrBefore(std::int64_t arrival_ns);
    /// The first and the last sample's keys; none in a session without samples.
    std::optional<std::pair<SampleKey, SampleKey>> sampleSpan();
    /// Where each step of a walk began: the walking samples (isWalkingState) whose step number
    /// differs from the previous walking sample's, in time order. Reads the samples' step and
    /// state columns only.
    std::vector<StepStart> stepStarts();

    /// The parameter values in force each time they changed, in order (none in schema 1).
    std::vector<ParameterSetRecord> parameterSets();
    /// The operator's markers by time (none in a schema 1 file).
    std::vector<SessionMarker> markers();
    /// What this file cannot do because of its schema version (empty for the current one):
    /// a schema 1 file has no raw inputs to re-run and takes no notes or markers.
    std::string limitations() const;
    bool canRerun() const { return schemaVersion_ >= 2; }

    /// Every event in recording order.
    std::vector<SessionEvent> events();
    void forEachEvent(const std::function<void(const SessionEvent&)>& f);

private:
    SqliteDatabase open(const std::string& path);
    void checkIdentity();
    void checkIntegrity();
    void checkTables(Depth depth);
    void readMetadata();
    void readTimeOrigin();
    void noteWarnings();

    bool logMissing_ = false;         ///< a WAL-mode file without its -wal
    std::optional<SessionCopy> copy_; ///< read in the file's place (outlives db_)
    SqliteDatabase db_;
    int schemaVersion_ = 0;
    SessionMetadata metadata_;
    std::int64_t timeOrigin_ns_ = 0;
    std::vector<std::string> warnings_;
};

} // namespace zmp::session
