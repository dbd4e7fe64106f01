#pragma once

#include "session/RecordingSummary.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace zmp::session {

/// One session file of a folder as a listing shows it, read from its metadata only (no sample
/// is read: a folder of 1,000 sessions lists in well under a second).
struct CatalogEntry {
    std::string file;                        ///< the file's path
    int schemaVersion = 0;                   ///< 0 when the file could not be read
    bool closed = false;                     ///< the recording closed properly
    std::optional<RecordingSummary> summary; ///< none after a crash or in schema 1 files
    std::string note;                        ///< the operator's note, if any
    std::string problem; ///< why it could not be read, or what it lacks (warnings); else empty
    bool readable() const { return schemaVersion != 0; }
};

/// The `*.db` files directly in `folder`, by file name, each with what its metadata says. A
/// file that is not a readable session is listed with its problem, never skipped silently.
/// Throws SessionError (Io) when the folder cannot be read, naming it. At most `limit` files
/// (the rest counted in `leftOut`, when given).
std::vector<CatalogEntry> listSessions(const std::string& folder, std::size_t limit = 100000,
                                       std::size_t* leftOut = nullptr);

/// How a listing names a session's ending: the summary's, else "not_closed" (a crash, or still
/// recording), else "unknown" (a closed file of schema 1, which kept no summary).
std::string endingOf(const CatalogEntry& entry);

} // namespace zmp::session
