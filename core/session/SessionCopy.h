#pragma once

#include <string>

namespace zmp::session {

/// A private copy of a session file and its write-ahead log (`-wal`) in a temporary directory of
/// its own, removed with this object. SQLite cannot read a file in WAL mode whose `-shm` index
/// is missing and cannot be created (a crashed recording copied into a read-only folder, or on
/// read-only media); it can read this copy, which is what the folder holds. Move-only.
class SessionCopy {
public:
    /// Copies `path` and `path-wal`; throws SessionError (Io) when either cannot be copied.
    explicit SessionCopy(const std::string& path);
    ~SessionCopy();
    SessionCopy(SessionCopy&& other) noexcept;
    SessionCopy& operator=(SessionCopy&&) = delete;
    SessionCopy(const SessionCopy&) = delete;
    SessionCopy& operator=(const SessionCopy&) = delete;

    /// The copy of the session file, its log beside it.
    const std::string& path() const { return copy_; }

private:
    std::string directory_;
    std::string copy_;
};

} // namespace zmp::session
