#include "SessionSwingInput.h"

#include "Command.h"
#include "SessionSubcommands.h"

#include <cstdio>
#include <stdexcept>

namespace zmp::cli {

session::SessionEstimate readSessionSwingInput(const QString& file, std::optional<double> sensorX,
                                               const char* command) {
    session::SessionReader reader = openSessionFile(file);
    const std::string where = printable(reader.path());
    session::SessionEstimate in;
    try {
        in = session::estimateRecordedWalk(reader, sensorX);
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    } catch (const session::UnknownSensorReach& e) {
        throw UsageError(where + ": " + e.what() + "; give --sensor-x");
    } catch (const std::invalid_argument& e) { // EstimationError, gait::ParameterError
        throw UsageError(where + ": " + e.what());
    }
    for (const std::string& warning : in.warnings()) {
        std::fprintf(stderr, "zmpctl %s: warning: %s: %s\n", command, where.c_str(),
                     warning.c_str());
    }
    return in;
}

void checkSessionFileCount(const QStringList& files) {
    if (files.isEmpty()) {
        throw UsageError("missing the session FILE");
    }
    if (files.size() > kMaxSessionFiles) {
        throw UsageError(QStringLiteral("%1 session files: at most %2 at once")
                             .arg(files.size())
                             .arg(kMaxSessionFiles)
                             .toStdString());
    }
}

} // namespace zmp::cli
