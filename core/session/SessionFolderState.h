#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace zmp::session {

/// What a listing of session folders (listSessions) depends on, taken cheaply (one stat a file,
/// no file opened): the `*.db` files of each folder with their size and modification time, and
/// which SQLite companions (-wal, -shm, -journal) lie beside each. A file with its -wal beside
/// it is being written (a recording, this console's or another's, or one that crashed): only
/// that it is there counts, not its size or time, which its writer changes at every commit and
/// checkpoint and which SQLite touches whenever a reader opens the log (as root it hands the
/// log's owner over, a change the folder's watcher reports). It is listed again when it closes
/// (its -wal goes). Two equal states list the same, so a browser lists again only when the
/// state changed (finding 8: the recording's own companions kept it listing for ever).
class SessionFolderState {
public:
    SessionFolderState() = default;
    /// The state of `folders` now; a folder that cannot be read is part of the state as such.
    static SessionFolderState of(const std::vector<std::string>& folders);

    bool operator==(const SessionFolderState&) const = default;

private:
    struct File {
        std::string path;
        std::string companions; ///< the suffixes present: "-wal-shm", ...
        std::int64_t size = -1; ///< -1 when written now (see above)
        std::int64_t modified_ns = -1;
        bool operator==(const File&) const = default;
    };
    std::vector<File> files_;             ///< by path
    std::vector<std::string> unreadable_; ///< the folders that could not be read
};

} // namespace zmp::session
