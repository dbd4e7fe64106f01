// zmpctl session: the subcommands over recorded sessions, one file each (SessionSubcommands.h):
// info, export, metrics (eqs. 12-13), list, note, mark, estimate (eqs. 9-10).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include <cstdio>

namespace zmp::cli {

namespace {

struct Sub {
    const char* name;
    const char* summary;
    int (*run)(const QStringList&);
};

constexpr Sub kSubs[] = {
    {"info", "metadata, counts, duration and steps of a session", &runSessionInfo},
    {"export", "its samples or events as CSV", &runSessionExport},
    {"metrics", "XN_RMS and NM_RMS per step and for the walk (eqs. 12-13)", &runSessionMetrics},
    {"list", "the sessions of a folder, from their summaries (list [DIR])", &runSessionList},
    {"note", "sets a closed session's note (note FILE TEXT)", &runSessionNote},
    {"mark", "adds a marker at a session time (mark FILE TIME TEXT)", &runSessionMark},
    {"estimate", "alpha_e and H_e (eqs. 9-10) per session and over all (estimate FILE...)",
     &runSessionEstimate},
};

void printSubs(std::FILE* out) {
    std::fprintf(
        out, "Usage: zmpctl session <info|export|metrics|list|note|mark|estimate> ... [options]\n"
             "       zmpctl session <subcommand> --help\n\n");
    for (const Sub& sub : kSubs) {
        std::fprintf(out, "  %-8s %s\n", sub.name, sub.summary);
    }
}

} // namespace

int runSession(const QStringList& arguments) {
    // arguments: {"session", SUB, ...}
    const QString sub = arguments.value(1);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printSubs(stdout);
        return Ok;
    }
    for (const Sub& s : kSubs) {
        if (sub == QLatin1String(s.name)) {
            return s.run(arguments.mid(1));
        }
    }
    printSubs(stderr);
    throw UsageError(sub.isEmpty() ? std::string("missing the subcommand (info, export, metrics)")
                                   : "unknown subcommand '" + sub.toStdString() + "'");
}

} // namespace zmp::cli
