#pragma once
// zmpctl session rerun --record: the re-run written as a session that names its source.

#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/SessionEvent.h"
#include "session/SessionReader.h"
#include "session/SessionWriter.h"

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace zmp::cli {

/// Refuses (exit 2) an output that is the recording, through any link, or one of SQLite's
/// companions of it (-wal, -shm, -journal), and (exit 5) one that exists: a session is never
/// written over.
void refuseRecordOverSource(const QString& out, const QString& source);

/// The re-run written as a session: its samples as they come, then its parameter sets; the file
/// is removed when anything fails before finish() (written whole or not at all).
class RerunRecording {
public:
    /// IoFailure when the file cannot be created.
    RerunRecording(const std::string& path, const session::SessionReader& source,
                   const std::string& parameters, const std::string& settingsText);
    ~RerunRecording();
    RerunRecording(const RerunRecording&) = delete;
    RerunRecording& operator=(const RerunRecording&) = delete;

    void add(const session::LoopSample& s);
    void add(const session::SessionEvent& e) { events_.push_back(e); }
    /// Writes what is left and the parameter sets, and closes the session (`ended`: the
    /// recorded walk's outcome).
    void finish(const std::vector<session::ParameterSetRecord>& sets, const std::string& ended);

private:
    void flush();

    std::string path_;
    std::optional<session::SessionWriter> writer_;
    std::vector<session::LoopSample> batch_;
    std::vector<session::SessionEvent> events_;
    bool done_ = false;
};

} // namespace zmp::cli
