#include "WalkProgress.h"

#include <QString>

namespace zmp::experiment {

std::string progressText(const WalkProgress& p) {
    // QString::number is locale-free (the C locale), whatever the program's locale.
    return QStringLiteral("[%1/%2] %3 seed %4: %5, %6 of %7 steps, XN_RMS %8, NM_RMS %9 deg%10")
        .arg(p.done)
        .arg(p.total)
        .arg(QString::fromStdString(p.label))
        .arg(p.seed)
        .arg(QString::fromUtf8(loop::machineName(p.outcome)))
        .arg(p.stepsDone)
        .arg(p.steps)
        .arg(QString::number(p.xnRms, 'f', 3))
        .arg(QString::number(p.nmRmsDeg, 'f', 2))
        .arg(p.recorded ? QString() : QStringLiteral(" (not recorded)"))
        .toStdString();
}

} // namespace zmp::experiment
