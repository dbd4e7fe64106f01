#pragma once
// Link keys on disk (docs/protocol.md, "Keys"): one key a file, readable by its owner only,
// the text `zmp-link-key-v1 ` and 32 hex digits on one line. zmpctl key new writes them in
// the user's config folder; every program reads one given by path (--key FILE).

#include "link/Authenticator.h"

#include <QString>
#include <QStringList>

#include <stdexcept>

namespace zmp::link {

class KeyFileError : public std::runtime_error {
public:
    enum class Kind {
        Unreadable, ///< missing, not a file, cannot be read or written
        Refused,    ///< malformed, or readable by others than its owner, or a bad name
    };
    KeyFileError(Kind kind, const std::string& what)
        : std::runtime_error(what)
        , kind_(kind) {}
    [[nodiscard]] Kind kind() const { return kind_; }

private:
    Kind kind_;
};

/// Reads at most a few hundred bytes of `path`; throws KeyFileError naming the file and what
/// is wrong (a key others can read is refused: it is no secret any more).
LinkKey readKeyFile(const QString& path);

/// The folder `zmpctl key new` writes to: AppConfigLocation/keys.
QString keyFolder();
/// A new random key (the operating system's random source) in keyFolder()/NAME.key, created
/// with mode 0600 from the start and never over an existing file; returns its path. NAME:
/// 1 to 64 of A-Z a-z 0-9 . _ - , not starting with a dot.
QString writeNewKey(const QString& name);
/// The names of the keys in keyFolder(), sorted.
QStringList listKeys();

/// The key's fingerprint for people (the first 8 hex digits of its SipHash of nothing): names
/// a key in a listing or a log without showing it.
QString fingerprint(const LinkKey& key);

} // namespace zmp::link
