#include "loop/LatencyWindow.h"

#include "loop/Percentile.h"

#include <vector>

namespace zmp::loop {

void LatencyWindow::add(std::int64_t atNs, double latencyS) {
    samples_.emplace_back(atNs, latencyS);
    if (samples_.size() > kMaxSamples) {
        samples_.pop_front();
    }
}

LatencySummary LatencyWindow::summary(std::int64_t nowNs) {
    while (!samples_.empty() && samples_.front().first < nowNs - spanNs_) {
        samples_.pop_front();
    }
    LatencySummary s;
    s.samples = samples_.size();
    if (samples_.empty()) {
        return s;
    }
    std::vector<double> values;
    values.reserve(samples_.size());
    for (const auto& [at, latency] : samples_) {
        values.push_back(latency);
    }
    s.p50_s = nearestRankPercentile(values, 0.5);
    s.p99_s = nearestRankPercentile(values, 0.99);
    s.max_s = nearestRankPercentile(std::move(values), 1.0);
    return s;
}

} // namespace zmp::loop
