#pragma once

#include "session/LoopSample.h"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace zmp::widgets {

/// A stretch of a walk in one support phase of one step (the plots shade it and number it).
struct PhaseSpan {
    double begin_s = 0; ///< the plots' time (SampleHistory::time) where it began
    double end_s = 0;   ///< ... and where it ended so far
    session::SupportPhase phase = session::SupportPhase::Double;
    int step = 0; ///< the gait's step k
};

/// The loop samples the plots show (GUI thread only), the plots' one data source: the live
/// console fills it from the loop's ring, replay from a recorded session. Bounded: the last
/// `duration` seconds and never more than `capacity` samples (by default 10 min at 100 Hz:
/// 60 000 samples of about 370 bytes, 22 MB). Plots read it in place through ChannelSeries;
/// revision() tells them whether to replot.
///
/// Its time axis is the robot's clock, kept running across a new run: when the clock goes back
/// (a reconnect, the simulator restarted) the new samples continue one period after the last
/// ones instead of folding over them, and the place is kept as a break (runBreaks()).
class SampleHistory {
public:
    static constexpr double kDefaultDuration_s = 600.0;
    static constexpr std::size_t kDefaultCapacity = 60000;

    explicit SampleHistory(double duration_s = kDefaultDuration_s,
                           std::size_t capacity = kDefaultCapacity);

    void append(const session::LoopSample& sample);
    void clear();

    double duration() const { return duration_s_; }
    std::size_t capacity() const { return capacity_; }
    std::size_t size() const { return samples_.size(); }
    const session::LoopSample& at(std::size_t i) const { return samples_[i]; }
    /// Sample i's place on the plots' time axis, in seconds (its robot time, continued).
    double time(std::size_t i) const { return times_[i]; }
    /// Every sample's time(), oldest first (for a reader going through many in order).
    const std::deque<double>& times() const { return times_; }
    bool empty() const { return samples_.empty(); }
    /// Incremented by every change: plots replot only when it moved.
    std::uint64_t revision() const { return revision_; }
    /// The number of sample 0 among every sample ever appended (clear() included): what a
    /// reader caching per-sample values (ChannelSeries) follows the trimming with.
    std::uint64_t firstNumber() const { return appended_ - samples_.size(); }
    /// Newest and oldest sample's time(), 0 when empty.
    double latestTime() const { return times_.empty() ? 0.0 : times_.back(); }
    double earliestTime() const { return times_.empty() ? 0.0 : times_.front(); }
    /// The samples [first, last) whose time is in [t0, t1], with one more on each side when there
    /// is one (so that a curve reaches the edges of its window).
    std::pair<std::size_t, std::size_t> range(double t0, double t1) const;
    /// The index of the sample nearest to time t (size() when empty).
    std::size_t nearest(double t) const;
    /// The walk's support phases in the history, oldest first (walking and stopping only).
    const std::deque<PhaseSpan>& phases() const { return phases_; }
    /// Where a new run began (the robot's clock went back), on the time axis, oldest first.
    const std::deque<double>& runBreaks() const { return breaks_; }

private:
    void trackPhase(const session::LoopSample& sample, double t);
    void trim();

    double duration_s_;
    std::size_t capacity_;
    std::deque<session::LoopSample> samples_;
    std::deque<double> times_;
    std::deque<PhaseSpan> phases_;
    std::deque<double> breaks_;
    double offset_s_ = 0;    ///< time() - robot time of the current run
    bool phaseOpen_ = false; ///< the last sample was walking: a span continues
    std::uint64_t revision_ = 0;
    std::uint64_t appended_ = 0; ///< samples ever appended
};

} // namespace zmp::widgets
