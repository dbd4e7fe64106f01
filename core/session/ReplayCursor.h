#pragma once

#include "session/ReplayClock.h"
#include "session/SessionReader.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace zmp::session {

/// A time-based cursor over a recorded session (issue 14): the replay's position is a time on
/// the session's ReplayClock (the robot's own clock; arrival time for a recording without it),
/// not a row; the current sample is the last one stamped at or before it. Memory is bounded:
/// it holds one page of samples around the position and pages through the file by the
/// arrival-time index, so a seek is a few indexed queries whatever the session's length.
/// Not thread-safe (one owner).
class ReplayCursor {
public:
    /// The page a seek reads (the rest is read as playing reaches it).
    static constexpr std::size_t kSeekPageSamples = 256;

    /// Over `reader`'s samples (the reader must outlive the cursor), at its start.
    /// `pageSamples`: the most samples held (at least 16).
    explicit ReplayCursor(SessionReader& reader, std::size_t pageSamples = 4096);

    /// The clock the position is on.
    const ReplayClock& clock() const { return clock_; }
    /// Time of the first and the last sample (0 and 0 without samples).
    double start_s() const { return clock_.start_s(); }
    double end_s() const { return clock_.end_s(); }
    bool empty() const { return !span_; }
    double position_s() const { return position_s_; }
    bool atEnd() const { return position_s_ >= end_s(); }

    /// The last sample at or before the position; nullptr before the first one.
    const LoopSample* current() const;

    /// Moves to time `t_s`, clamped to [start_s, end_s].
    void seek(double t_s);
    /// Moves forward to `t_s` (clamped to end_s), handing every sample passed, in time order,
    /// to `f` (those after the old position, up to and including the new one). Moving back
    /// is seek()'s.
    void advanceTo(double t_s, const std::function<void(const LoopSample&)>& f);
    /// One control period forward: to the next sample's time (false at the last sample).
    bool stepForward();
    /// One control period back: to the previous sample's time (false at the first sample).
    bool stepBack();

    /// The samples of the `window_s` seconds up to the position (at most `limit`, the newest
    /// kept), in time order: what the plots show after a seek.
    std::vector<LoopSample> history(double window_s, std::size_t limit) const;

    /// The replay time of a monotonic arrival time (an event's): ReplayClock::timeOfArrival.
    double timeOfArrival(std::int64_t arrival_ns) const { return clock_.timeOfArrival(arrival_ns); }

private:
    double timeAt(std::size_t i) const { return clock_.timeOf(page_[i]); }
    void loadAround(const KeyedSample& at);
    bool ensureNext();
    bool ensurePrevious();

    SessionReader& reader_;
    std::size_t pageSamples_;
    ReplayClock clock_;
    std::optional<std::pair<SampleKey, SampleKey>> span_;
    double position_s_ = 0;
    std::vector<KeyedSample> page_; ///< consecutive samples in time order
    /// page_[index_] is the current sample; -1: the position is before page_[0] (and page_[0]
    /// is the first sample of the session).
    std::ptrdiff_t index_ = -1;
};

} // namespace zmp::session
