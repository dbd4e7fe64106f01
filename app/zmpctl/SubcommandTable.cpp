#include "SubcommandTable.h"

#include "CliOptions.h"

#include <cstdio>
#include <string>

namespace zmp::cli {

namespace {

std::string names(std::span<const Subcommand> subs, const char* separator) {
    std::string out;
    for (const Subcommand& s : subs) {
        out += (out.empty() ? "" : separator) + std::string(s.name);
    }
    return out;
}

void printSubs(std::FILE* out, const char* command, std::span<const Subcommand> subs) {
    std::fprintf(out,
                 "Usage: zmpctl %s <%s> ... [options]\n       zmpctl %s <subcommand> --help\n\n",
                 command, names(subs, "|").c_str(), command);
    for (const Subcommand& sub : subs) {
        std::fprintf(out, "  %-8s %s\n", sub.name, sub.summary);
    }
}

} // namespace

int runSubcommand(const char* command, std::span<const Subcommand> subs,
                  const QStringList& arguments) {
    const QString sub = arguments.value(1);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printSubs(stdout, command, subs);
        return Ok;
    }
    for (const Subcommand& s : subs) {
        if (sub == QLatin1String(s.name)) {
            return s.run(arguments.mid(1));
        }
    }
    printSubs(stderr, command, subs);
    throw UsageError(sub.isEmpty() ? "missing the subcommand (" + names(subs, ", ") + ")"
                                   : "unknown subcommand '" +
                                         sub.left(kQuotedInputChars).toStdString() + "'");
}

} // namespace zmp::cli
