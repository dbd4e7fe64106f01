#include "session/SessionCatalog.h"

#include "session/SessionError.h"
#include "session/SessionReader.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace zmp::session {

namespace {

CatalogEntry entryOf(const std::string& path) {
    CatalogEntry entry;
    entry.file = path;
    try {
        const SessionReader reader(path, SessionReader::Depth::Metadata);
        entry.schemaVersion = reader.schemaVersion();
        entry.closed = reader.closed();
        entry.summary = reader.recordingSummary();
        const auto note = reader.metadata().values.find(metadata_key::kNote);
        if (note != reader.metadata().values.end()) {
            entry.note = note->second;
        }
        for (const std::string& w : reader.warnings()) {
            entry.problem += (entry.problem.empty() ? "" : "; ") + w;
        }
    } catch (const SessionError& e) {
        entry.schemaVersion = 0;
        entry.problem = e.what();
    }
    return entry;
}

} // namespace

std::vector<CatalogEntry> listSessions(const std::string& folder, std::size_t limit,
                                       std::size_t* leftOut) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        throw SessionError(SessionError::Kind::Io, folder + ": not a folder");
    }
    std::vector<std::string> files;
    std::size_t skipped = 0;
    std::filesystem::directory_iterator it(folder, ec);
    if (ec) {
        throw SessionError(SessionError::Kind::Io, folder + ": cannot be read: " + ec.message());
    }
    for (const std::filesystem::directory_iterator end; it != end; it.increment(ec)) {
        const std::filesystem::path& p = it->path();
        if (p.extension() == ".db" && it->is_regular_file(ec)) {
            if (files.size() < limit) {
                files.push_back(p.string());
            } else {
                ++skipped;
            }
        }
    }
    if (ec) {
        throw SessionError(SessionError::Kind::Io, folder + ": cannot be read: " + ec.message());
    }
    if (leftOut) {
        *leftOut = skipped;
    }
    std::sort(files.begin(), files.end());
    std::vector<CatalogEntry> entries;
    entries.reserve(files.size());
    for (const std::string& f : files) {
        entries.push_back(entryOf(f));
    }
    return entries;
}

std::string endingOf(const CatalogEntry& entry) {
    if (entry.summary) {
        return entry.summary->ended;
    }
    return entry.closed || !entry.readable() ? "unknown" : "not_closed";
}

} // namespace zmp::session
