#pragma once

#include "loop/WalkResult.h"

#include <QLabel>

namespace zmp::widgets {

/// The console's walk (a loop::WalkRun, issue 12) as the operator sees it: in progress with
/// the steps asked and done, then its typed outcome, why, and its result (the steps walked, the
/// mean XN_RMS and NM_RMS over them, eqs. 12-13), as zmp-console --walk prints it. Its
/// `outcome` property is "walking" in progress, then the outcome's machine name.
class WalkSummary : public QLabel {
    Q_OBJECT
public:
    explicit WalkSummary(QWidget* parent = nullptr);

    QString outcome() const { return property("outcome").toString(); }

public slots:
    /// A walk of `steps` steps began (0: until stopped).
    void showStarted(int steps);
    /// A step of the walk in progress ended (BalanceLoop::stepFinished).
    void showStepEnded();
    /// The walk ended (loop::WalkRun::finished): its result, complete.
    void showResult(const zmp::loop::WalkResult& result);

private:
    void showProgress();

    int stepsWanted_ = 0;
    int stepsDone_ = 0;
};

} // namespace zmp::widgets
