#pragma once

#include <QString>

namespace zmp::app {

/// Where the user guide is: installed, <share>/zmp-console/doc/user-guide.md (the package
/// installs it with its images, packaging/CMakeLists.txt); from the build tree, the source
/// tree's docs/ beside its resources/ (resources::ResourceLocator's folders either way).
struct UserGuideLocation {
    QString path;     ///< empty when not found
    QString searched; ///< the folders looked in, for the message

    static UserGuideLocation find();
};

} // namespace zmp::app
