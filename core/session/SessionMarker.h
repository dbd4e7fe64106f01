#pragma once

#include <string>

namespace zmp::session {

/// The operator's text at a moment of a session ("slipped here"), added while recording or
/// afterwards (zmpctl session mark, the console).
struct SessionMarker {
    double time_s = 0;    ///< session time (s since the session's origin, as exports show it)
    std::string text;     ///< UTF-8
    std::string addedUtc; ///< when it was added, ISO 8601 UTC

    bool operator==(const SessionMarker&) const = default;
};

} // namespace zmp::session
