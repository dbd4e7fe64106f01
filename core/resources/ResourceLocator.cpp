#include "resources/ResourceLocator.h"

#include <cstdlib>
#include <system_error>
#include <utility>

namespace zmp::resources {

namespace {

/// The running executable, from the kernel (Linux: the product's only system); empty when the
/// link cannot be read, so that the installed folder is then simply not among the candidates.
std::filesystem::path currentExecutable() {
    std::error_code ec;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return {};
    }
    return exe;
}

/// Whether `path` lies inside `folder` (both made absolute and normal; no file is touched).
/// False when either cannot be made absolute.
bool isInside(const std::filesystem::path& path, const std::filesystem::path& folder) {
    std::error_code ec;
    const auto p = std::filesystem::absolute(path, ec).lexically_normal();
    if (ec) {
        return false;
    }
    const auto f = std::filesystem::absolute(folder, ec).lexically_normal();
    if (ec) {
        return false;
    }
    const auto rel = p.lexically_relative(f);
    return !rel.empty() && *rel.begin() != "..";
}

} // namespace

ResourceLocator::ResourceLocator(std::vector<std::filesystem::path> folders)
    : folders_(std::move(folders)) {}

ResourceLocator ResourceLocator::forThisProgram() {
    return forExecutable(currentExecutable());
}

ResourceLocator ResourceLocator::forExecutable(const std::filesystem::path& executable) {
    std::vector<std::filesystem::path> folders;
    if (const char* env = std::getenv("ZMP_RESOURCES"); env && *env) {
        folders.emplace_back(env);
    }
    if (!executable.empty()) {
        folders.push_back(installedFolderFor(executable));
        if (isInside(executable, ZMP_BINARY_DIR)) {
            folders.emplace_back(ZMP_SOURCE_RESOURCES);
        }
    }
    return ResourceLocator(std::move(folders));
}

std::optional<std::filesystem::path>
ResourceLocator::find(const std::filesystem::path& relative) const {
    for (const auto& folder : folders_) {
        auto candidate = folder / relative;
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec)) {
            return candidate;
        }
    }
    return std::nullopt;
}

std::filesystem::path ResourceLocator::installedFolderFor(const std::filesystem::path& executable) {
    return (executable.parent_path() / ".." / "share" / "zmp-console").lexically_normal();
}

} // namespace zmp::resources
