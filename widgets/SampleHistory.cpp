#include "widgets/SampleHistory.h"

namespace zmp::widgets {

void SampleHistory::append(const session::LoopSample& sample) {
    // A robot clock that went backwards is a new run (reconnected, simulator restarted): the
    // old curve would otherwise fold over the new one.
    if (!samples_.empty() && sample.robotTime_s < samples_.back().robotTime_s) {
        samples_.clear();
    }
    samples_.push_back(sample);
    trim();
    ++revision_;
}

void SampleHistory::clear() {
    samples_.clear();
    ++revision_;
}

void SampleHistory::setWindow(double window_s) {
    window_s_ = window_s;
    trim();
    ++revision_;
}

void SampleHistory::trim() {
    const double oldest = samples_.back().robotTime_s - window_s_;
    while (samples_.size() > 1 && samples_.front().robotTime_s < oldest) {
        samples_.pop_front();
    }
}

} // namespace zmp::widgets
