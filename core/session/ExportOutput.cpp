#include "session/ExportOutput.h"

#include "control/Errors.h"
#include "control/TextFile.h"

#include <system_error>

namespace zmp::session {

std::string exportOutputProblem(const std::filesystem::path& output,
                                const std::filesystem::path& recording) {
    try {
        control::refuseOutputOnInput(output, {recording});
    } catch (const control::InputError& e) {
        return e.what();
    }
    // The companions by name: they need not exist now to be written over later. Absolute
    // first: weakly_canonical leaves a relative name that does not exist relative, and
    // "walk.db-wal" never matched "/here/walk.db" + "-wal" (zmpctl wrote its CSV over the log).
    std::error_code error;
    const auto named =
        std::filesystem::weakly_canonical(std::filesystem::absolute(output, error), error).string();
    const auto base =
        std::filesystem::weakly_canonical(std::filesystem::absolute(recording, error), error)
            .string();
    for (const char* suffix : {"-wal", "-shm", "-journal"}) {
        if (named == base + suffix) {
            return output.string() + " is the recording's " + (suffix + 1) +
                   " file: writing it would destroy the recording";
        }
    }
    return {};
}

} // namespace zmp::session
