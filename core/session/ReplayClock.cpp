#include "session/ReplayClock.h"

#include <cmath>

namespace zmp::session {

ReplayClock::ReplayClock(SessionReader& reader)
    : reader_(reader)
    , origin_ns_(reader.timeOrigin_ns())
    , span_(reader.sampleSpan()) {
    if (!span_) {
        return;
    }
    const std::vector<KeyedSample> first = reader_.samplesAfter(std::nullopt, 1);
    const std::vector<KeyedSample> last =
        reader_.samplesBefore(SampleKey{span_->second.arrival_ns, span_->second.seq + 1}, 1);
    if (first.empty() || last.empty()) { // the file changed under us: arrival is all we have
        return;
    }
    const double robotFirst = first.front().sample.robotTime_s;
    const double robotLast = last.front().sample.robotTime_s;
    // A robot clock that never ran (0 throughout: not recorded) or ran backwards (restarted)
    // cannot place the samples: arrival can.
    if (std::isfinite(robotFirst) && std::isfinite(robotLast) && robotLast > robotFirst) {
        kind_ = Kind::Robot;
    }
    start_s_ = timeOf(first.front());
    end_s_ = timeOf(last.front());
}

std::string ReplayClock::explanation() const {
    if (kind_ == Kind::Robot) {
        return "Replay on the robot's clock (each sample's robot time stamp).";
    }
    return "This recording has no usable robot time stamps: it replays on the console's arrival "
           "time (a lock-step recording then plays faster than the robot walked).";
}

double ReplayClock::timeOf(const KeyedSample& k) const {
    if (kind_ == Kind::Robot) {
        return k.sample.robotTime_s;
    }
    return static_cast<double>(k.key.arrival_ns - origin_ns_) / 1e9;
}

double ReplayClock::timeOfArrival(std::int64_t arrival_ns) const {
    if (kind_ == Kind::Arrival) {
        return static_cast<double>(arrival_ns - origin_ns_) / 1e9;
    }
    const auto at = reader_.sampleAtOrBefore(arrival_ns);
    return at ? timeOf(*at) : start_s_;
}

double ReplayClock::timeOfSessionTime(double t_s) const {
    return timeOfArrival(origin_ns_ + static_cast<std::int64_t>(std::llround(t_s * 1e9)));
}

std::optional<KeyedSample> ReplayClock::sampleAtOrBefore(double t_s) const {
    if (!span_ || !std::isfinite(t_s)) {
        return std::nullopt;
    }
    if (kind_ == Kind::Arrival) {
        return reader_.sampleAtOrBefore(origin_ns_ +
                                        static_cast<std::int64_t>(std::llround(t_s * 1e9)));
    }
    if (t_s < start_s_) {
        return std::nullopt;
    }
    // The largest arrival whose sample's robot time is at most t_s: the first sample's arrival
    // qualifies (start_s_ <= t_s), the answer is within [lo, hi].
    std::int64_t lo = span_->first.arrival_ns;
    std::int64_t hi = span_->second.arrival_ns;
    while (lo < hi) {
        const std::int64_t mid = lo + (hi - lo + 1) / 2;
        const auto s = reader_.sampleAtOrBefore(mid);
        if (s && timeOf(*s) <= t_s) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    return reader_.sampleAtOrBefore(lo);
}

} // namespace zmp::session
