#include "widgets/SampleHistory.h"

#include "session/PerformanceIndexes.h"

#include <algorithm>

namespace zmp::widgets {

namespace {
constexpr double kFallbackPeriod_s = 0.01; // the paper's 100 Hz, when one sample gives no period
}

SampleHistory::SampleHistory(double duration_s, std::size_t capacity)
    : duration_s_(duration_s > 0 ? duration_s : kDefaultDuration_s)
    , capacity_(std::max<std::size_t>(capacity, 1)) {}

void SampleHistory::append(const session::LoopSample& sample) {
    if (!samples_.empty() && sample.robotTime_s + offset_s_ < times_.back()) {
        // The robot's clock went back: a new run (reconnected, simulator restarted). It goes on
        // one period after the last sample rather than folding the new curve over the old one.
        const double period = samples_.size() > 1
                                  ? samples_.back().robotTime_s - samples_[size() - 2].robotTime_s
                                  : kFallbackPeriod_s;
        offset_s_ = times_.back() + (period > 0 ? period : kFallbackPeriod_s) - sample.robotTime_s;
        breaks_.push_back(sample.robotTime_s + offset_s_);
        phaseOpen_ = false;
    }
    const double t = sample.robotTime_s + offset_s_;
    samples_.push_back(sample);
    times_.push_back(t);
    ++appended_;
    trackPhase(sample, t);
    trim();
    ++revision_;
}

void SampleHistory::trackPhase(const session::LoopSample& sample, double t) {
    if (!session::isWalkingState(sample.state)) {
        phaseOpen_ = false;
        return;
    }
    if (phaseOpen_ && phases_.back().phase == sample.phase && phases_.back().step == sample.step) {
        phases_.back().end_s = t;
        return;
    }
    // A new span starts where the last one ended, so that the shading has no gaps.
    const double begin = phaseOpen_ ? phases_.back().end_s : t;
    phases_.push_back({begin, t, sample.phase, sample.step});
    phaseOpen_ = true;
}

void SampleHistory::clear() {
    samples_.clear();
    times_.clear();
    phases_.clear();
    breaks_.clear();
    offset_s_ = 0;
    phaseOpen_ = false;
    ++revision_;
}

void SampleHistory::trim() {
    const double oldest = times_.back() - duration_s_;
    while (samples_.size() > capacity_ || (samples_.size() > 1 && times_.front() < oldest)) {
        samples_.pop_front();
        times_.pop_front();
    }
    while (!phases_.empty() && phases_.front().end_s < times_.front()) {
        phases_.pop_front();
    }
    while (!breaks_.empty() && breaks_.front() < times_.front()) {
        breaks_.pop_front();
    }
}

std::pair<std::size_t, std::size_t> SampleHistory::range(double t0, double t1) const {
    auto first = std::lower_bound(times_.begin(), times_.end(), t0);
    auto last = std::upper_bound(first, times_.end(), t1);
    if (first != times_.begin())
        --first;
    if (last != times_.end())
        ++last;
    return {static_cast<std::size_t>(first - times_.begin()),
            static_cast<std::size_t>(last - times_.begin())};
}

std::size_t SampleHistory::nearest(double t) const {
    if (times_.empty())
        return 0;
    const auto after = std::lower_bound(times_.begin(), times_.end(), t);
    if (after == times_.begin())
        return 0;
    if (after == times_.end())
        return times_.size() - 1;
    const auto before = after - 1;
    return static_cast<std::size_t>((t - *before <= *after - t ? before : after) - times_.begin());
}

} // namespace zmp::widgets
