#pragma once
// The loop's latency (sensor frame arrival to joint command written, both on the monotonic
// clock, link/MonotonicClock.h) over a sliding window of the last seconds, for the link panel.
// Loop thread only; bounded in time and in count.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace zmp::loop {

/// Percentiles of the latency in the window; NaN without samples.
struct LatencySummary {
    std::size_t samples = 0;
    double p50_s = std::nan("");
    double p99_s = std::nan("");
    double max_s = std::nan("");
};

class LatencyWindow {
public:
    static constexpr std::int64_t kDefaultSpanNs = 10'000'000'000; ///< 10 s
    /// At most this many samples (10 s at 10 kHz): older ones go first.
    static constexpr std::size_t kMaxSamples = 100'000;

    explicit LatencyWindow(std::int64_t spanNs = kDefaultSpanNs)
        : spanNs_(spanNs) {}

    /// A command written `latencyS` after its frame arrived, at `atNs`.
    void add(std::int64_t atNs, double latencyS);
    /// Forgets what is older than the span before `nowNs`, then summarises the rest.
    LatencySummary summary(std::int64_t nowNs);
    void clear() { samples_.clear(); }
    std::size_t size() const { return samples_.size(); }

private:
    std::int64_t spanNs_;
    std::deque<std::pair<std::int64_t, double>> samples_; ///< (written at, latency), in time order
};

} // namespace zmp::loop
