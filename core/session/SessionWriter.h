#pragma once

#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/RecordingTally.h"
#include "session/SampleBlock.h"
#include "session/SampleInserter.h"
#include "session/SessionEvent.h"
#include "session/SessionMetadata.h"
#include "session/SqliteDatabase.h"

#include <cstdint>
#include <span>
#include <string>

namespace zmp::session {

/// Writes one session file (docs/session-format.md): creates the schema and the metadata, then
/// appends samples and events in transactions. Plain and synchronous: the Recorder runs it on
/// its own thread. Not thread-safe.
class SessionWriter {
public:
    struct Options {
        bool replaceExisting = false; ///< otherwise an existing file is refused
        /// synchronous=FULL: each commit also survives a power loss (an fsync per commit).
        /// Off: synchronous=NORMAL, which in WAL mode loses nothing committed when the program
        /// crashes, only possibly the last commits when the machine itself goes down.
        bool syncEveryCommit = false;
        int busyTimeout_ms = 5000; ///< how long a commit waits for another writer's lock
    };

    /// Creates the file, its schema and metadata in one transaction. Empty software version and
    /// start time are filled with this program's version and the current UTC time. Throws
    /// SessionError (Io when the file exists or cannot be created), std::invalid_argument when
    /// `metadata.values` uses one of the fixed keys.
    SessionWriter(const std::string& path, const SessionMetadata& metadata, const Options& options);
    SessionWriter(const std::string& path, const SessionMetadata& metadata);
    // Not movable: the prepared statements point at this object's connection.
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    /// Appends rows in one transaction (all or nothing: rolled back on failure, then thrown).
    void write(std::span<const LoopSample> samples, std::span<const SessionEvent> events,
               std::span<const ParameterSetRecord> parameterSets = {});
    /// The same for samples in blocks (the Recorder's queue's), block after block, in order.
    void writeBlocks(std::span<const SampleBlock> sampleBlocks,
                     std::span<const SessionEvent> events,
                     std::span<const ParameterSetRecord> parameterSets = {});

    /// Copies what the write-ahead log holds into the file (a PASSIVE checkpoint: it waits for
    /// no reader), so that the file alone keeps what was committed up to now should the log be
    /// lost with a crash. True when the whole log was copied. Also done once at creation.
    bool checkpoint();

    /// Ends the session: writes end_time_utc and the summary (metadata `summary`; `ended`: how
    /// the recording ended, "unknown" when empty; `gait`: the gait walked last when it is not
    /// the metadata's, which the console's operator may change), folds the write-ahead log into
    /// the file and leaves a single self-contained file (journal_mode=DELETE). Idempotent.
    void close(const std::string& ended = {}, const std::string& gait = {});

    /// The file's size in bytes as SQLite sees it (pages in the file and its log).
    std::uint64_t fileBytes();

    const SessionMetadata& metadata() const { return metadata_; }

private:
    template <class Blocks>
    void writeRows(const Blocks& sampleBlocks, std::span<const SessionEvent> events,
                   std::span<const ParameterSetRecord> parameterSets);

    SessionMetadata metadata_;
    RecordingTally tally_; ///< refers to metadata_
    SqliteDatabase db_;
    SampleInserter insertSamples_;
    SqliteStatement insertEvent_;
    SqliteStatement insertParameterSet_;
    SqliteStatement insertMetadata_;
    bool closed_ = false;
};

} // namespace zmp::session
