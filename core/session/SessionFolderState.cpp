#include "session/SessionFolderState.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>

namespace zmp::session {

namespace {

constexpr const char* kCompanions[] = {"-wal", "-shm", "-journal"};

bool exists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

} // namespace

SessionFolderState SessionFolderState::of(const std::vector<std::string>& folders) {
    SessionFolderState state;
    for (const std::string& folder : folders) {
        std::error_code ec;
        std::filesystem::directory_iterator it(folder, ec);
        // The same files listSessions() takes: `*.db`, regular (a link to one included).
        for (const std::filesystem::directory_iterator end; !ec && it != end; it.increment(ec)) {
            const std::filesystem::path& p = it->path();
            struct stat st {};
            if (p.extension() != ".db" || ::stat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
                continue;
            }
            File f;
            f.path = p.string();
            for (const char* suffix : kCompanions) {
                if (exists(f.path + suffix)) {
                    f.companions += suffix;
                }
            }
            if (!exists(f.path + "-wal")) {
                f.size = static_cast<std::int64_t>(st.st_size);
                f.modified_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 +
                                st.st_mtim.tv_nsec;
            }
            state.files_.push_back(std::move(f));
        }
        if (ec) {
            state.unreadable_.push_back(folder);
        }
    }
    std::sort(state.files_.begin(), state.files_.end(),
              [](const File& a, const File& b) { return a.path < b.path; });
    return state;
}

} // namespace zmp::session
