#include "link/KeyFile.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QStandardPaths>

#include <zmp_mac.h>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace zmp::link {

namespace {

const QByteArray kMagic = QByteArrayLiteral("zmp-link-key-v1 ");
constexpr qint64 kMaxKeyFileBytes = 256; // the line is 49 bytes; nothing longer is a key

[[noreturn]] void fail(KeyFileError::Kind kind, const QString& path, const QString& what) {
    throw KeyFileError(kind, (path + QStringLiteral(": ") + what).toStdString());
}

QString hex(const LinkKey& key) {
    return QString::fromLatin1(
        QByteArray(reinterpret_cast<const char*>(key.data()), qsizetype(key.size())).toHex());
}

} // namespace

LinkKey readKeyFile(const QString& path) {
    struct stat info {};
    const QByteArray native = QFile::encodeName(path);
    if (::stat(native.constData(), &info) != 0) {
        fail(KeyFileError::Kind::Unreadable, path, QString::fromLocal8Bit(std::strerror(errno)));
    }
    if (!S_ISREG(info.st_mode)) {
        fail(KeyFileError::Kind::Unreadable, path, QStringLiteral("not a regular file"));
    }
    if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
        fail(KeyFileError::Kind::Refused, path,
             QStringLiteral("readable by others than its owner (mode %1): the key is no secret; "
                            "make a new one, or chmod 600 it if nobody else could read it")
                 .arg(info.st_mode & 07777, 4, 8, QLatin1Char('0')));
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        fail(KeyFileError::Kind::Unreadable, path, file.errorString());
    }
    const QByteArray text = file.read(kMaxKeyFileBytes + 1).trimmed();
    if (text.size() > kMaxKeyFileBytes || !text.startsWith(kMagic)) {
        fail(KeyFileError::Kind::Refused, path,
             QStringLiteral("not a link key (expected one line 'zmp-link-key-v1 ' and 32 hex "
                            "digits, as zmpctl key new writes)"));
    }
    const QByteArray digits = text.mid(kMagic.size());
    static const QRegularExpression kHex(QStringLiteral("^[0-9a-fA-F]{32}$"));
    if (!kHex.match(QString::fromLatin1(digits)).hasMatch()) {
        fail(KeyFileError::Kind::Refused, path,
             QStringLiteral("the key is not 32 hex digits (128 bits)"));
    }
    const QByteArray bytes = QByteArray::fromHex(digits);
    LinkKey key{};
    std::memcpy(key.data(), bytes.constData(), key.size());
    return key;
}

QString keyFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) +
           QStringLiteral("/keys");
}

QString writeNewKey(const QString& name) {
    static const QRegularExpression kName(QStringLiteral("^[A-Za-z0-9_-][A-Za-z0-9._-]{0,63}$"));
    if (!kName.match(name).hasMatch()) {
        fail(KeyFileError::Kind::Refused, name,
             QStringLiteral("a key's name is 1 to 64 of A-Z a-z 0-9 . _ - (not starting with "
                            "a dot)"));
    }
    const QString folder = keyFolder();
    if (!QDir().mkpath(folder)) {
        fail(KeyFileError::Kind::Unreadable, folder, QStringLiteral("cannot create the folder"));
    }
    ::chmod(QFile::encodeName(folder).constData(), 0700);
    const QString path = folder + QLatin1Char('/') + name + QStringLiteral(".key");
    LinkKey key{};
    fillRandom(key);
    const QByteArray line = kMagic + hex(key).toLatin1() + '\n';
    // O_EXCL: never over an existing key (a robot may hold it); 0600 from creation, so the
    // key is never readable by others, not even for a moment.
    const int fd = ::open(QFile::encodeName(path).constData(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) {
        const int e = errno;
        fail(e == EEXIST ? KeyFileError::Kind::Refused : KeyFileError::Kind::Unreadable, path,
             e == EEXIST ? QStringLiteral("a key of this name exists: choose another name")
                         : QString::fromLocal8Bit(std::strerror(e)));
    }
    const bool written =
        ::write(fd, line.constData(), std::size_t(line.size())) == line.size() && ::fsync(fd) == 0;
    const int e = errno;
    ::close(fd);
    if (!written) {
        ::unlink(QFile::encodeName(path).constData());
        fail(KeyFileError::Kind::Unreadable, path, QString::fromLocal8Bit(std::strerror(e)));
    }
    return path;
}

QStringList listKeys() {
    QStringList names;
    const QDir folder(keyFolder());
    for (const QString& file :
         folder.entryList({QStringLiteral("*.key")}, QDir::Files, QDir::Name)) {
        names << file.chopped(4);
    }
    return names;
}

QString fingerprint(const LinkKey& key) {
    static const std::uint8_t nothing = 0;
    const std::uint64_t tag = zmp_siphash24(key.data(), &nothing, 0);
    return QStringLiteral("%1").arg(tag >> 32, 8, 16, QLatin1Char('0'));
}

} // namespace zmp::link
