#pragma once
// A link key file as `zmpctl key new` writes it (docs/protocol.md, "Keys"): one line,
// "zmp-link-key-v1 " and 32 hex digits, readable by its owner only.

#include "link/Authenticator.h"

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

namespace zmp::test {

inline QString writeKeyFile(const QTemporaryDir& dir, const QString& name,
                            const link::LinkKey& key) {
    const QString path = dir.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write("zmp-link-key-v1 " + QByteArray(reinterpret_cast<const char*>(key.data()), 16).toHex() +
            "\n");
    f.close();
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return path;
}

} // namespace zmp::test
