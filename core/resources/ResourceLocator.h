#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace zmp::resources {

/// The one home of "where are my resource files" (the default SVR model, the gait sample, the
/// icon): an ordered list of folders laid out as the repository's resources/ folder is
/// (control/, gait/, robot/, icons/). The first folder holding a file wins. No Qt, no global
/// state: each caller asks forThisProgram() or builds one from its own folders (tests).
class ResourceLocator {
public:
    explicit ResourceLocator(std::vector<std::filesystem::path> folders);

    /// The folders of the running program, in order:
    ///  1. $ZMP_RESOURCES, when set and not empty (an operator's or a test's override);
    ///  2. <the executable's folder>/../share/zmp-console: the installed layout (the Debian
    ///     package puts the programs in /usr/bin and the resources in /usr/share/zmp-console),
    ///     found from the executable so that any prefix works;
    ///  3. the source tree's resources/, only for a program that runs from inside the build
    ///     tree it was built in: an installed copy never looks into a source tree, even where
    ///     one exists at the path it was built from.
    static ResourceLocator forThisProgram();

    /// The same folders for an executable at `executable` (forThisProgram() passes its own).
    static ResourceLocator forExecutable(const std::filesystem::path& executable);

    /// <folder>/<relative> of the first folder where it is a regular file; nullopt when none.
    /// `relative` is a path below the resources folder, e.g. "control/default-svr.model".
    std::optional<std::filesystem::path> find(const std::filesystem::path& relative) const;

    const std::vector<std::filesystem::path>& folders() const { return folders_; }

    /// The installed resources folder for an executable at `executable`:
    /// <its folder>/../share/zmp-console, normalised.
    static std::filesystem::path installedFolderFor(const std::filesystem::path& executable);

private:
    std::vector<std::filesystem::path> folders_;
};

} // namespace zmp::resources
