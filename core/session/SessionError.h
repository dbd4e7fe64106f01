#pragma once

#include <stdexcept>
#include <string>

namespace zmp::session {

/// Why a session file could not be written or read. Callers map the kind to their own error
/// codes (zmpctl: Io and Busy -> 5, the others -> 2).
class SessionError : public std::runtime_error {
public:
    enum class Kind {
        Io,           ///< the file cannot be opened, created, read or written
        NotASession,  ///< not a ZMP Console session: not SQLite, another application's, bad shape
        NewerSchema,  ///< a session of a newer schema than this program reads
        Corrupt,      ///< a session file that is truncated or damaged
        InvalidValue, ///< a session whose rows hold values a session cannot hold
        Busy, ///< another connection held the file's write lock for longer than the busy timeout
    };

    SessionError(Kind kind, const std::string& message)
        : std::runtime_error(message)
        , kind_(kind) {}

    Kind kind() const { return kind_; }

private:
    Kind kind_;
};

} // namespace zmp::session
