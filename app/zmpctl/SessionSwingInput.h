#pragma once
// The swing phases of recorded sessions as zmpctl session estimate and zmpctl hlaw --session
// read them: one file at a time, its X_S, its alpha_e and H_e (eqs. 9-10), and what keeps it
// from being a point of the H law.

#include "estimation/SwingEstimate.h"
#include "session/SessionSwing.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace zmp::cli {

/// The most session files one command reads (each is read and let go before the next).
inline constexpr qsizetype kMaxSessionFiles = 10000;

struct SessionSwingInput {
    QString file;
    session::SessionSwing swing;
    double sensorX_m = 0;
    estimation::SwingEstimate estimate{};
};

/// Reads FILE's swing phases and estimates alpha_e and H_e. X_S: `sensorX` when given, else
/// the session's. Throws UsageError / IoFailure naming the file (no single-support samples, an
/// X_S that is no length, a file that is no session); warns on standard error of samples
/// beyond X_S and of unmeasured ones.
SessionSwingInput readSessionSwingInput(const QString& file, std::optional<double> sensorX,
                                        const char* command);

/// Refuses more than kMaxSessionFiles, or none.
void checkSessionFileCount(const QStringList& files);

} // namespace zmp::cli
