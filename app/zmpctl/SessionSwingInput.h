#pragma once
// The recorded walks as zmpctl session estimate and zmpctl hlaw --session read them: one file at
// a time, through core's one estimate of a session (session::estimateRecordedWalk), its
// problems as zmpctl's exit codes and warnings.

#include "session/SessionEstimate.h"
#include "session/SessionEstimates.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace zmp::cli {

/// The most session files one command reads (each is read and let go before the next): as
/// many as the console's estimate reads.
inline constexpr auto kMaxSessionFiles =
    static_cast<qsizetype>(session::SessionEstimates::kMaxSessions);

/// Reads FILE's swing phases and estimates alpha_e and H_e. X_S: `sensorX` when given, else
/// the session's. Throws UsageError / IoFailure naming the file (no single-support samples, an
/// X_S that is no length, a file that is no session); warns on standard error of samples
/// beyond X_S and of unmeasured ones.
session::SessionEstimate readSessionSwingInput(const QString& file, std::optional<double> sensorX,
                                               const char* command);

/// Refuses more than kMaxSessionFiles, or none.
void checkSessionFileCount(const QStringList& files);

} // namespace zmp::cli
