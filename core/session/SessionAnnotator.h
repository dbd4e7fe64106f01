#pragma once

#include "session/SqliteDatabase.h"

#include <cstddef>
#include <string>

namespace zmp::session {

/// Adds the operator's text to a closed session file: its note (metadata `note`) and markers
/// (text at a session time, table `markers`). The file is checked as SessionReader checks it
/// first; one of schema 1 is read-only, and one that did not close is refused (its recorder may
/// still be writing it, or it needs its -wal). Each change is one transaction: the file is
/// never left half-written. Throws SessionError (InvalidValue for a text or time refused).
class SessionAnnotator {
public:
    /// The longest note or marker text, in bytes.
    static constexpr std::size_t kMaxTextBytes = 64 * 1024;

    explicit SessionAnnotator(const std::string& path);

    /// Sets the session's note (replacing the previous one); empty clears it.
    void setNote(const std::string& text);
    /// Adds a marker at session time `time_s` (0 .. the session's duration).
    void addMarker(double time_s, const std::string& text);

    /// The session's duration (s of session time): the latest time a marker may point at.
    double duration_s() const { return duration_s_; }

private:
    void checkText(const std::string& text, const char* what) const;

    double duration_s_ = 0;
    SqliteDatabase db_;
};

} // namespace zmp::session
