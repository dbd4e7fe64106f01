// zmpctl key: the link's keys (docs/protocol.md, "Keys"; docs/cli.md): `key new NAME` writes a
// new random key readable by its owner only, `key list` lists the keys of the config folder.
#include "CliOptions.h"
#include "Command.h"

#include "link/KeyFile.h"

#include <cstdio>

namespace zmp::cli {

namespace {

[[noreturn]] void rethrow(const link::KeyFileError& e) {
    if (e.kind() == link::KeyFileError::Kind::Unreadable) {
        throw IoFailure(e.what());
    }
    throw UsageError(e.what());
}

int runNew(const QStringList& arguments) {
    CliParser parser(QStringLiteral("key new"),
                     QStringLiteral("Writes a new random 128-bit link key, NAME.key in the "
                                    "config folder, readable by its owner only (0600); never "
                                    "over an existing key. Prints its fingerprint and path."));
    parser.addPositional(QStringLiteral("NAME"), QStringLiteral("The key's name."));
    if (!parser.parse(arguments, 1)) {
        return Ok;
    }
    if (parser.positional().size() != 2) { // the subcommand's own name, then NAME
        throw UsageError("give the key's name: zmpctl key new NAME");
    }
    try {
        const QString path = link::writeNewKey(parser.positional().at(1));
        // The path last: it may hold spaces ("ZMP Console").
        std::printf("%s %s\n", qPrintable(link::fingerprint(link::readKeyFile(path))),
                    qPrintable(path));
    } catch (const link::KeyFileError& e) {
        rethrow(e);
    }
    return Ok;
}

int runList(const QStringList& arguments) {
    CliParser parser(QStringLiteral("key list"),
                     QStringLiteral("Lists the keys of the config folder: name, fingerprint "
                                    "(or why the key is refused) and path, one a line."));
    if (!parser.parse(arguments)) {
        return Ok;
    }
    for (const QString& name : link::listKeys()) {
        const QString path = link::keyFolder() + QLatin1Char('/') + name + QStringLiteral(".key");
        QString status;
        try {
            status = link::fingerprint(link::readKeyFile(path));
        } catch (const link::KeyFileError& e) {
            status = QStringLiteral("refused (%1)").arg(printable(QString::fromUtf8(e.what())));
        }
        std::printf("%s %s %s\n", qPrintable(printable(name)), qPrintable(status),
                    qPrintable(printable(path)));
    }
    return Ok;
}

} // namespace

int runKey(const QStringList& arguments) {
    // arguments: {"key", SUB, ...}
    const QString sub = arguments.value(1);
    if (sub == QLatin1String("new")) {
        return runNew(arguments.mid(1));
    }
    if (sub == QLatin1String("list")) {
        return runList(arguments.mid(1));
    }
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        std::printf("Usage: zmpctl key new NAME | zmpctl key list\n");
        return Ok;
    }
    std::fprintf(stderr, "Usage: zmpctl key new NAME | zmpctl key list\n");
    throw UsageError(sub.isEmpty()
                         ? std::string("missing the subcommand (new, list)")
                         : "unknown subcommand '" + printable(sub, 40).toStdString() + "'");
}

} // namespace zmp::cli
