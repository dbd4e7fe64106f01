#include "UserGuideLocation.h"

#include "resources/ResourceLocator.h"

#include <QStringList>

namespace zmp::app {

UserGuideLocation UserGuideLocation::find() {
    const auto locator = resources::ResourceLocator::forThisProgram();
    UserGuideLocation where;
    QStringList folders;
    for (const auto& folder : locator.folders()) {
        folders << QString::fromStdString(folder.string());
    }
    where.searched = folders.join(QStringLiteral(", "));
    // Installed beside the other resources; in the source tree, docs/ is resources/'s sibling.
    for (const char* relative : {"doc/user-guide.md", "../docs/user-guide.md"}) {
        if (const auto found = locator.find(relative)) {
            where.path = QString::fromStdString(found->lexically_normal().string());
            break;
        }
    }
    return where;
}

} // namespace zmp::app
