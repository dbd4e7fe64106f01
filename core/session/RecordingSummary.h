#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace zmp::session {

/// What a session was, in a few fields, written into its metadata (key `summary`, JSON) when
/// the recording closes, so that a folder of sessions lists without reading their samples
/// (zmpctl session list, the console's browser). NaN where a number is unknown; empty where a
/// text is.
struct RecordingSummary {
    static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

    std::string startUtc;         ///< start_time_utc
    double duration_s = kUnknown; ///< first sample's arrival to the last one's
    std::string robot;            ///< robot_id
    std::string gait;             ///< metadata `gait` ("designed", a file's label)
    std::string reference;        ///< the reference in force at the end (fixed, kurt, proposed)
    double alpha = kUnknown;      ///< α in force at the end
    std::string hMode;            ///< how H was set (h-mode: constant or law)
    double h = kUnknown;          ///< H in force at the end (constant H)
    double hSlope = kUnknown;     ///< the H law's slope, eq. 11's form
    double hIntercept = kUnknown; ///< and intercept
    std::string controller;       ///< svr, pd, none
    std::uint64_t steps = 0;      ///< steps walked (with walking samples)
    std::string ended;            ///< how it ended: the walk's outcome, or "unknown"
    double xnRms = kUnknown;      ///< XN_RMS over the walk's steps, eq. 12
    double nmRms_deg = kUnknown;  ///< NM_RMS over the walk's steps, eq. 13, degrees

    /// One JSON object; NaN as null; locale-free.
    std::string toJson() const;
    /// Reads toJson's object; throws SessionError (InvalidValue) naming `path` when it is not.
    static RecordingSummary fromJson(const std::string& json, const std::string& path);
};

} // namespace zmp::session
