#include "session/SessionCopy.h"

#include "session/SessionError.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

namespace zmp::session {

namespace {

std::string makeDirectory(const std::string& original) {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    const std::string pattern =
        ((ec ? std::filesystem::path("/tmp") : base) / "zmp-session-XXXXXX").string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) {
        throw SessionError(SessionError::Kind::Io,
                           original + ": cannot make a temporary copy to read it from");
    }
    return name.data();
}

} // namespace

SessionCopy::SessionCopy(const std::string& path)
    : directory_(makeDirectory(path))
    , copy_((std::filesystem::path(directory_) / "session.db").string()) {
    for (const char* suffix : {"", "-wal"}) {
        std::error_code ec;
        std::filesystem::copy_file(path + suffix, copy_ + suffix, ec);
        if (ec) {
            const std::string why = ec.message();
            std::filesystem::remove_all(directory_, ec);
            throw SessionError(SessionError::Kind::Io,
                               path + suffix + ": cannot be copied to read it: " + why);
        }
    }
}

SessionCopy::~SessionCopy() {
    if (!directory_.empty()) {
        std::error_code ec;
        std::filesystem::remove_all(directory_, ec); // best effort: it is in the temp folder
    }
}

SessionCopy::SessionCopy(SessionCopy&& other) noexcept
    : directory_(std::exchange(other.directory_, {}))
    , copy_(std::move(other.copy_)) {}

} // namespace zmp::session
