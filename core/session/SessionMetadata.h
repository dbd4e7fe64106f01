#pragma once

#include <map>
#include <string>

namespace zmp::session {

/// What a session says about itself, stored as key/value rows of its metadata table
/// (docs/session-format.md). The three named fields have fixed keys; `values` holds the rest:
/// the robot description (JSON), the controller, the parameters (JSON), X_S, notes.
struct SessionMetadata {
    std::string softwareVersion; ///< key software_version; the recorder fills in its own
    std::string startTimeUtc;    ///< key start_time_utc, ISO 8601 UTC; the recorder fills in now
    std::string robotId;         ///< key robot_id
    std::map<std::string, std::string> values; ///< every other key, in key order

    bool operator==(const SessionMetadata&) const = default;
};

/// The fixed keys of the metadata table.
namespace metadata_key {
inline constexpr const char* kSoftwareVersion = "software_version";
inline constexpr const char* kStartTimeUtc = "start_time_utc";
inline constexpr const char* kRobotId = "robot_id";
/// Written when the recorder closes the session; absent after a crash.
inline constexpr const char* kEndTimeUtc = "end_time_utc";
/// The recording's summary (RecordingSummary, JSON), written when it closes; absent after a
/// crash and in files of schema 1.
inline constexpr const char* kSummary = "summary";
/// The operator's note on the whole session (SessionAnnotator, zmpctl session note).
inline constexpr const char* kNote = "note";
/// X_S in metres, eq. 12's normaliser, when the recording knows it (the metrics use it).
inline constexpr const char* kSensorX_m = "sensor_x_m";
} // namespace metadata_key

} // namespace zmp::session
