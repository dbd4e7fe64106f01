#pragma once
// Walks of the real simulator recorded as sessions by zmpctl (`zmpctl walk --simulate --steps N
// --swing-time T --record FILE --json`), for the tests of what is made of recorded walks.
#include "tst_ProgramRun.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

namespace zmp::test {

/// Records a walk of `steps` steps at swing time `swingTime_s` into `db`; "" when it walked,
/// else what went wrong (zmpctl's words).
inline QString recordSimulatedWalk(const QString& zmpctl, const QString& db, double swingTime_s,
                                   int steps = 4, int timeout_ms = 240000) {
    ProgramOptions options;
    options.timeout_ms = timeout_ms; // lock-step walks at the machine's pace
    const ProgramRun r =
        runProgram(zmpctl,
                   {"walk", "--simulate", "--steps", QString::number(steps), "--swing-time",
                    QString::number(swingTime_s), "--record", db, "--json"},
                   options);
    if (r.exitCode != 0) {
        return QStringLiteral("exit %1: %2%3").arg(r.exitCode).arg(r.err, r.outText());
    }
    const QString ended = QJsonDocument::fromJson(r.out).object()["ended"].toString();
    return ended == QLatin1String("walked") ? QString()
                                            : QStringLiteral("ended %1: %2").arg(ended, r.err);
}

} // namespace zmp::test
