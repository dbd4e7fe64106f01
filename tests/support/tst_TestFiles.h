#pragma once
// Files a test writes and reads back whole (the inputs it hands a program, the outputs it checks).

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

namespace zmp::test {

/// Writes `bytes` to DIR/NAME (replacing it); returns the path.
inline QString writeTestFile(const QTemporaryDir& dir, const QString& name,
                             const QByteArray& bytes) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        f.write(bytes);
    }
    return path;
}

/// The whole file, or nothing when it cannot be read.
inline QByteArray readTestFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace zmp::test
