#pragma once

#include "link/LinkStatistics.h"
#include "session/LoopSample.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <vector>

namespace zmp::app {

/// How a walk went, as zmpctl walk and zmp-console --walk report it (docs/cli.md): the steps
/// with their indexes (eqs. 12-13), how it ended, the link's statistics and the loop's latency
/// (sensor frame arrival to command written) over the samples taken while walking.
class WalkReport {
public:
    /// The exit statuses both programs give (zmpctl's ExitCode: never renumber).
    enum Status : int { Walked = 0, Failed = 1, Fell = 3, LinkLost = 4 };

    explicit WalkReport(int stepsWanted)
        : stepsWanted_(stepsWanted) {}

    /// A loop sample off the GUI ring: its latency counts when it was walking or stopping.
    void addSample(const session::LoopSample& sample);
    /// BalanceLoop::stepFinished.
    void addStep(int step, double xnRms, double nmRmsDeg, qulonglong samples);
    /// BalanceLoop::walkEnded ("walked", "fell", "link lost", ...), or why it never walked.
    void setEnded(const QString& how) { ended_ = how; }
    void setLinkStatistics(const link::LinkStatistics& statistics) { link_ = statistics; }
    void setRingDrops(quint64 drops) { ringDrops_ = drops; }

    const QString& ended() const { return ended_; }
    int stepsDone() const { return static_cast<int>(xn_.size()); }
    Status status() const;
    /// The latency percentile p in [0, 1] in seconds (NaN without samples).
    double latencyPercentile(double p) const;
    std::size_t latencySamples() const { return latencies_.size(); }

    /// The summary as one JSON object; `extra` members are added to it.
    QJsonObject toJson(const QJsonObject& extra = {}) const;
    /// The summary as lines of text for a terminal.
    QString toText() const;

private:
    int stepsWanted_;
    QString ended_ = QStringLiteral("timed out");
    QJsonArray perStep_;
    std::vector<double> xn_;
    std::vector<double> nm_;
    std::vector<double> latencies_;
    link::LinkStatistics link_;
    quint64 ringDrops_ = 0;
};

} // namespace zmp::app
