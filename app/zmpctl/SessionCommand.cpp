// zmpctl session: the subcommands over recorded sessions, one file each (SessionSubcommands.h):
// info, export, metrics (eqs. 12-13), list, note, mark, estimate (eqs. 9-10), rerun.
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"
#include "SubcommandTable.h"

namespace zmp::cli {

int runSession(const QStringList& arguments) {
    static constexpr Subcommand kSubs[] = {
        {"info", "metadata, counts, duration and steps of a session", &runSessionInfo},
        {"export", "its samples or events as CSV", &runSessionExport},
        {"metrics", "XN_RMS and NM_RMS per step and for the walk (eqs. 12-13)", &runSessionMetrics},
        {"list", "the sessions of a folder, from their summaries (list [DIR])", &runSessionList},
        {"note", "sets a closed session's note (note FILE TEXT)", &runSessionNote},
        {"mark", "adds a marker at a session time (mark FILE TIME TEXT)", &runSessionMark},
        {"estimate", "alpha_e and H_e (eqs. 9-10) per session and over all (estimate FILE...)",
         &runSessionEstimate},
        {"rerun", "a recorded walk through a fresh pipeline with other parameters (open loop)",
         &runSessionRerun},
    };
    return runSubcommand("session", kSubs, arguments);
}

} // namespace zmp::cli
