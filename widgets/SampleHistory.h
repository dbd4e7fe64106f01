#pragma once

#include "session/LoopSample.h"

#include <cstdint>
#include <deque>

namespace zmp::widgets {

/// The recent loop samples the live plots show (GUI thread only): the last `window` seconds of
/// robot time. Plots read it through ChannelSeries; revision() tells them whether to replot.
class SampleHistory {
public:
    explicit SampleHistory(double window_s = 20.0)
        : window_s_(window_s) {}

    void append(const session::LoopSample& sample);
    void clear();
    void setWindow(double window_s);

    double window() const { return window_s_; }
    std::size_t size() const { return samples_.size(); }
    const session::LoopSample& at(std::size_t i) const { return samples_[i]; }
    bool empty() const { return samples_.empty(); }
    /// Incremented by every change: plots replot only when it moved.
    std::uint64_t revision() const { return revision_; }
    /// Newest sample's robot time, 0 when empty.
    double latestTime() const { return samples_.empty() ? 0.0 : samples_.back().robotTime_s; }

private:
    void trim();

    double window_s_;
    std::deque<session::LoopSample> samples_;
    std::uint64_t revision_ = 0;
};

} // namespace zmp::widgets
