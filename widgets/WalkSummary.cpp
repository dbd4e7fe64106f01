#include "widgets/WalkSummary.h"

#include <QJsonObject>

namespace zmp::widgets {

namespace {

QString stepsText(int done, int wanted) {
    return wanted > 0 ? QObject::tr("%1 of %2 steps").arg(done).arg(wanted)
                      : QObject::tr("%1 steps (until stopped)").arg(done);
}

/// A mean index of the summary; "–" when there is none (no step walked).
QString index(const QJsonValue& v, int decimals) {
    return v.isDouble() ? QString::number(v.toDouble(), 'f', decimals) : QStringLiteral("–");
}

} // namespace

WalkSummary::WalkSummary(QWidget* parent)
    : QLabel(parent) {
    setObjectName("walkSummary");
    setWordWrap(true);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setProperty("outcome", QString());
    setText(tr("No walk yet"));
}

void WalkSummary::showStarted(int steps) {
    stepsWanted_ = steps;
    stepsDone_ = 0;
    setProperty("outcome", QStringLiteral("walking"));
    showProgress();
}

void WalkSummary::showStepEnded() {
    if (outcome() == QLatin1String("walking")) {
        ++stepsDone_;
        showProgress();
    }
}

void WalkSummary::showProgress() {
    setText(tr("Walk in progress: %1").arg(stepsText(stepsDone_, stepsWanted_)));
}

void WalkSummary::showResult(const loop::WalkResult& result) {
    // The same numbers as the --walk summary (WalkResult::toJson), so both say the same.
    const QJsonObject summary = result.toJson();
    const QString ended = QString::fromLatin1(loop::machineName(result.ended().outcome));
    setProperty("outcome", ended);
    // "Walk: walked 4 of 4 steps", "Walk: fell, 2 of 4 steps": the outcome's machine name
    // first, as the summary's `ended` says it.
    setText(tr("Walk: %1, %2; XN_RMS %3, NM_RMS %4°\n%5")
                .arg(ended,
                     stepsText(result.stepsDone(), summary.value("steps_wanted").toInt()) +
                         (result.stepCutShort() >= 0
                              ? tr(" (step %1 cut short)").arg(result.stepCutShort())
                              : QString()),
                     index(summary.value("xn_rms"), 3), index(summary.value("nm_rms"), 2),
                     QString::fromStdString(result.ended().reason)));
}

} // namespace zmp::widgets
