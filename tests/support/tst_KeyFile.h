#pragma once
// A link key file for a test, as `zmpctl key new` writes it (docs/protocol.md, "Keys"): the
// text `zmp-link-key-v1 ` and 32 hex digits on one line, mode 0600 unless asked otherwise.

#include "link/Authenticator.h"

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

namespace zmp::test {

inline QString writeKeyFile(const QTemporaryDir& dir, const QString& name, const link::LinkKey& key,
                            QFileDevice::Permissions permissions = QFileDevice::ReadOwner |
                                                                   QFileDevice::WriteOwner) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write("zmp-link-key-v1 " +
            QByteArray(reinterpret_cast<const char*>(key.data()), int(key.size())).toHex() + "\n");
    f.close();
    f.setPermissions(permissions);
    return path;
}

} // namespace zmp::test
