#include "widgets/WalkSummary.h"

#include <QJsonObject>

namespace zmp::widgets {

namespace {

QString stepsText(int done, int wanted) {
    // "1 of 4 steps", "1 step (until stopped)": the noun agrees with its number.
    return wanted > 0 ? QObject::tr("%1 of %2")
                            .arg(done)
                            .arg(QString::fromStdString(loop::stepCount(wanted)))
                      : QObject::tr("%1 (until stopped)")
                            .arg(QString::fromStdString(loop::stepCount(done)));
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
    const loop::WalkOutcome outcome = result.ended().outcome;
    setProperty("outcome", QString::fromLatin1(loop::machineName(outcome))); // as `ended` says it
    // "Walk: walked, 4 of 4 steps", "Walk: the robot fell, 2 of 4 steps": the outcome in words
    // (the machine name is for scripts: the summary's `ended`, this label's `outcome`).
    setText(tr("Walk: %1, %2; XN_RMS %3, NM_RMS %4°\n%5")
                .arg(QString::fromLatin1(loop::operatorWords(outcome)),
                     stepsText(result.stepsDone(), summary.value("steps_wanted").toInt()) +
                         (result.stepCutShort() >= 0
                              ? tr(" (step %1 cut short)").arg(result.stepCutShort())
                              : QString()),
                     index(summary.value("xn_rms"), 3), index(summary.value("nm_rms"), 2),
                     QString::fromStdString(result.ended().reason)));
}

} // namespace zmp::widgets
