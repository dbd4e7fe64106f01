#pragma once

#include "session/SessionEvent.h"

#include <cstddef>
#include <string>
#include <vector>

namespace zmp::session {

class ReplayClock;
class SessionReader;

/// What the replay's timeline marks on a recorded session, each at its time on the replay's
/// clock (ReplayClock: the robot's, or arrival time for a recording without it).
struct TimelineMark {
    enum class Kind {
        Step,      ///< a step of a walk began
        Fall,      ///< the robot fell (the loop held it, or the robot reported it)
        Hold,      ///< the loop went to holding for another reason (emergency stop, link lost)
        State,     ///< any other state change
        Parameter, ///< a parameter set applied or refused
        Marker,    ///< the operator's marker
        Other,     ///< link, robot, operator and system events
    };
    Kind kind = Kind::Other;
    double t_s = 0;
    std::string text;
};

/// The marks of a session in time order, and its span.
struct SessionTimeline {
    double start_s = 0; ///< first sample's time
    double end_s = 0;   ///< last sample's
    std::vector<TimelineMark> marks;
    /// True when there were more than kMaxTimelineMarks and the rest were left out.
    bool truncated = false;
};

/// The most marks a timeline holds (a timeline of a one-hour walk has ~1,800 steps).
inline constexpr std::size_t kMaxTimelineMarks = 100000;

/// How an event shows on the timeline. The state texts are the loop's ("walking -> holding:
/// the robot fell", core/loop's LoopStateMachine; "the robot reports a fall").
TimelineMark::Kind timelineKindOf(const SessionEvent& event);

/// Reads the steps (SessionReader::stepStarts), events and markers of `reader`'s session, placed
/// on `clock` (over the same reader). Throws SessionError as the reader does.
SessionTimeline readTimeline(SessionReader& reader, const ReplayClock& clock);

} // namespace zmp::session
