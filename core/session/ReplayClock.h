#pragma once

#include "session/SessionReader.h"

#include <cstdint>
#include <optional>
#include <string>

namespace zmp::session {

/// The time a replay runs on (issue 14): the robot's own clock, each sample's robot time stamp
/// (robot_time_s, the time the walk itself runs on), so a lock-step recording (the simulator in
/// lock-step, the AVR board), whose frames arrive far faster than the robot's time passes,
/// replays over the seconds the robot walked. A recording without usable robot time stamps
/// (none recorded, or a robot clock that does not increase from the first sample to the last)
/// replays on the console's arrival time instead, and says so (explanation()).
/// Times are seconds: robot time as the robot stamped it, or session time (seconds since
/// SessionReader::timeOrigin_ns()) on arrival. Robot time is taken to increase sample by
/// sample in arrival order, as the walk requires. Not thread-safe (the reader's owner's).
class ReplayClock {
public:
    enum class Kind { Robot, Arrival };

    /// Chooses the clock for `reader`'s session (the reader must outlive the clock).
    explicit ReplayClock(SessionReader& reader);

    Kind kind() const { return kind_; }
    /// What the window says of the clock it replays on.
    std::string explanation() const;

    /// Time of the first and the last sample (0 and 0 without samples).
    double start_s() const { return start_s_; }
    double end_s() const { return end_s_; }

    /// The replay time of a sample.
    double timeOf(const KeyedSample& k) const;
    /// The replay time of a monotonic arrival time (an event's, a step's start, a marker's):
    /// on the robot's clock, the time of the sample that arrived at or before it (the period
    /// the event followed; start_s() before the first sample).
    double timeOfArrival(std::int64_t arrival_ns) const;
    /// The same for a session time (a marker's time_s).
    double timeOfSessionTime(double t_s) const;

    /// The last sample whose replay time is at or before `t_s`; none before the first sample.
    /// On the robot's clock a search by halves over the arrival index (each step one indexed
    /// query), so a seek costs the same in an hour as in a minute.
    std::optional<KeyedSample> sampleAtOrBefore(double t_s) const;

private:
    SessionReader& reader_;
    Kind kind_ = Kind::Arrival;
    std::int64_t origin_ns_ = 0;
    std::optional<std::pair<SampleKey, SampleKey>> span_;
    double start_s_ = 0;
    double end_s_ = 0;
};

} // namespace zmp::session
