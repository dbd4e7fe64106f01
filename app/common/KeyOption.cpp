#include "KeyOption.h"

#include "link/KeyFile.h"

namespace zmp::cli {

QCommandLineOption keyOption() {
    return {QStringLiteral("key"),
            QStringLiteral("Authenticate the link with this key file (zmpctl key new NAME writes "
                           "one); without it the link is not authenticated, and a keyed peer "
                           "refuses it."),
            QStringLiteral("FILE")};
}

std::optional<link::LinkKey> keyFromOption(const CliParser& parser) {
    if (!parser.isSet(QStringLiteral("key"))) {
        return std::nullopt;
    }
    try {
        return link::readKeyFile(parser.value(QStringLiteral("key")));
    } catch (const link::KeyFileError& e) {
        const std::string what = std::string("--key ") + e.what();
        if (e.kind() == link::KeyFileError::Kind::Unreadable) {
            throw IoFailure(what);
        }
        throw UsageError(what);
    }
}

} // namespace zmp::cli
