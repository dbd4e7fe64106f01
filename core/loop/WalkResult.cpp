#include "loop/WalkResult.h"

#include "link/LinkStatisticsJson.h"
#include "loop/Percentile.h"

#include <algorithm>
#include <cmath>

namespace zmp::loop {

namespace {

QJsonValue number(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

double mean(const std::vector<double>& v) {
    if (v.empty())
        return std::nan("");
    double s = 0;
    for (double x : v)
        s += x;
    return s / static_cast<double>(v.size());
}

} // namespace

void WalkResult::addSample(const session::LoopSample& s) {
    if (s.state == session::LoopState::Walking || s.state == session::LoopState::Stopping) {
        latencies_.push_back(s.latency_s);
    }
}

void WalkResult::addStep(int step, double xnRms, double nmRmsDeg, qulonglong samples) {
    xn_.push_back(xnRms);
    nm_.push_back(nmRmsDeg);
    perStep_.append(QJsonObject{{"step", step},
                                {"xn_rms", number(xnRms)},
                                {"nm_rms", number(nmRmsDeg)},
                                {"samples", qint64(samples)},
                                {"complete", !nextCutShort_}});
    if (nextCutShort_) {
        cutShort_ = step;
        nextCutShort_ = false;
    }
}

double WalkResult::latencyPercentile(double p) const {
    return nearestRankPercentile(latencies_, p);
}

QJsonObject WalkResult::toJson(const QJsonObject& extra) const {
    QJsonObject summary{
        {"steps_done", stepsDone()},
        {"steps_wanted", stepsWanted_},
        {"step_cut_short", cutShort_ ? QJsonValue(*cutShort_) : QJsonValue()},
        {"ended", QString::fromLatin1(machineName(end_.outcome))},
        {"reason", QString::fromStdString(end_.reason)},
        {"xn_rms", number(mean(xn_))},
        {"nm_rms", number(mean(nm_))},
        {"per_step", perStep_},
        {"link", link::toJson(link_)}, // one key per reason a frame was rejected
        {"latency_us", QJsonObject{{"p50", number(latencyPercentile(0.5) * 1e6)},
                                   {"p99", number(latencyPercentile(0.99) * 1e6)},
                                   {"max", number(latencyPercentile(1.0) * 1e6)},
                                   {"samples", static_cast<qint64>(latencies_.size())}}},
        {"gui_ring_drops", qint64(ringDrops_)},
    };
    for (auto it = extra.begin(); it != extra.end(); ++it) {
        summary.insert(it.key(), it.value());
    }
    return summary;
}

QString WalkResult::toText() const {
    QString text = QStringLiteral("ended        %1 (%2)\nsteps        %3 of %4\nXN_RMS       %5\n"
                                  "NM_RMS       %6 deg\n")
                       .arg(QString::fromLatin1(machineName(end_.outcome)),
                            QString::fromStdString(end_.reason))
                       .arg(stepsDone())
                       .arg(stepsWanted_)
                       .arg(mean(xn_), 0, 'f', 4)
                       .arg(mean(nm_), 0, 'f', 3);
    for (const auto& s : perStep_) {
        const auto o = s.toObject();
        text += QStringLiteral("  step %1     XN_RMS %2  NM_RMS %3 deg  (%4 samples)\n")
                    .arg(o["step"].toInt())
                    .arg(o["xn_rms"].toDouble(std::nan("")), 0, 'f', 4)
                    .arg(o["nm_rms"].toDouble(std::nan("")), 0, 'f', 3)
                    .arg(o["samples"].toInteger());
    }
    if (cutShort_) {
        text += QStringLiteral("             step %1 was cut short by the walk's end: measured, "
                               "not counted\n")
                    .arg(*cutShort_);
    }
    text += QStringLiteral("link         %1 frames in, %2 out, %3 CRC errors, %4 sequence gaps, "
                           "%5 implausible frames dropped\n")
                .arg(link_.received.frames)
                .arg(link_.framesSent)
                .arg(link_.received.crcFailures)
                .arg(link_.received.seqGaps)
                .arg(link_.implausible.outOfSequence + link_.implausible.outOfWindow);
    text += QStringLiteral("latency      p50 %1 us, p99 %2 us, max %3 us\n")
                .arg(latencyPercentile(0.5) * 1e6, 0, 'f', 1)
                .arg(latencyPercentile(0.99) * 1e6, 0, 'f', 1)
                .arg(latencyPercentile(1.0) * 1e6, 0, 'f', 1);
    if (ringDrops_ > 0) {
        text += QStringLiteral("display ring %1 samples dropped\n").arg(ringDrops_);
    }
    return text;
}

} // namespace zmp::loop
