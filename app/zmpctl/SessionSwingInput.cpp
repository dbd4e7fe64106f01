#include "SessionSwingInput.h"

#include "Command.h"
#include "SessionSubcommands.h"

#include "estimation/EstimationError.h"

#include <cstdio>
#include <stdexcept>

namespace zmp::cli {

SessionSwingInput readSessionSwingInput(const QString& file, std::optional<double> sensorX,
                                        const char* command) {
    SessionSwingInput in;
    in.file = file;
    session::SessionReader reader = openSessionFile(file);
    try {
        in.swing = session::readSessionSwing(reader);
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
    const std::string where = printable(reader.path());
    if (sensorX) {
        in.sensorX_m = *sensorX;
    } else if (in.swing.sensorX_m) {
        in.sensorX_m = *in.swing.sensorX_m;
    } else {
        throw UsageError(where + ": its metadata sensor_x_m is not a positive length; give "
                                 "--sensor-x");
    }
    if (in.swing.samples.empty()) {
        throw UsageError(where + ": no single-support samples of a walk to estimate from (did "
                                 "the robot walk?)");
    }
    try {
        in.estimate = session::estimateSession(in.swing, in.sensorX_m);
    } catch (const std::invalid_argument& e) { // EstimationError, gait::ParameterError
        throw UsageError(where + ": " + e.what());
    }
    if (in.swing.unmeasured > 0) {
        std::fprintf(stderr,
                     "zmpctl %s: warning: %s: %zu single-support samples have no X_ZMP (nothing "
                     "loaded the feet) and are left out\n",
                     command, where.c_str(), in.swing.unmeasured);
    }
    if (in.estimate.beyondXs > 0) {
        std::fprintf(stderr,
                     "zmpctl %s: warning: %s: %d samples lie beyond +-X_S = %g m (the measured "
                     "ZMP left the foot)\n",
                     command, where.c_str(), in.estimate.beyondXs, in.sensorX_m);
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
