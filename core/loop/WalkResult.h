#pragma once

#include "link/LinkStatistics.h"
#include "loop/WalkOutcome.h"
#include "session/LoopSample.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

namespace zmp::loop {

/// How a walk went (WalkRun's result; zmpctl walk and zmp-console --walk print it, docs/cli.md):
/// the steps with their indexes (eqs. 12-13), how it ended and why, the link's statistics and
/// the loop's latency (sensor frame arrival to command written) over the samples taken while
/// walking.
class WalkResult {
public:
    explicit WalkResult(int stepsWanted)
        : stepsWanted_(stepsWanted) {}

    /// A loop sample off the GUI ring: its latency counts when it was walking or stopping.
    void addSample(const session::LoopSample& sample);
    /// BalanceLoop::stepFinished.
    void addStep(int step, double xnRms, double nmRmsDeg, qulonglong samples);
    /// BalanceLoop::stepCutShort: the next addStep() is of a step the walk's end cut short.
    void markNextStepCutShort() { nextCutShort_ = true; }
    /// How the walk ended (BalanceLoop::walkEnded), or why it never walked.
    void setEnded(WalkEnd end) { end_ = std::move(end); }
    void setLinkStatistics(const link::LinkStatistics& statistics) { link_ = statistics; }
    void setRingDrops(quint64 drops) { ringDrops_ = drops; }

    const WalkEnd& ended() const { return end_; }
    /// The steps walked to their end (a step cut short by the walk's end is measured, eqs.
    /// 12-13, but not counted: an emergency stop in step 4 of 4 walked 3 of 4).
    int stepsDone() const { return static_cast<int>(xn_.size()) - (cutShort_ ? 1 : 0); }
    /// The step the walk's end cut short, or -1.
    int stepCutShort() const { return cutShort_.value_or(-1); }
    /// The exit status of the outcome (loop::exitCode).
    int status() const { return exitCode(end_.outcome); }
    /// The latency percentile p in [0, 1] in seconds (NaN without samples).
    double latencyPercentile(double p) const;
    std::size_t latencySamples() const { return latencies_.size(); }

    /// The summary as one JSON object; `extra` members are added to it.
    QJsonObject toJson(const QJsonObject& extra = {}) const;
    /// The summary as lines of text for a terminal.
    QString toText() const;

private:
    int stepsWanted_;
    WalkEnd end_{WalkOutcome::TimedOut, "the walk has not ended"};
    QJsonArray perStep_;
    std::vector<double> xn_;
    std::vector<double> nm_;
    std::vector<double> latencies_;
    link::LinkStatistics link_;
    quint64 ringDrops_ = 0;
    bool nextCutShort_ = false;
    std::optional<int> cutShort_;
};

} // namespace zmp::loop
