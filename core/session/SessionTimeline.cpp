#include "session/SessionTimeline.h"

#include "session/ReplayClock.h"
#include "session/SessionReader.h"

#include <algorithm>

namespace zmp::session {

TimelineMark::Kind timelineKindOf(const SessionEvent& event) {
    using K = TimelineMark::Kind;
    const std::string& text = event.text;
    const bool fall =
        text.find("fell") != std::string::npos || text.find("reports a fall") != std::string::npos;
    switch (event.kind) {
    case SessionEvent::Kind::State:
        if (text.find("-> holding") != std::string::npos) {
            return fall ? K::Fall : K::Hold;
        }
        return K::State;
    case SessionEvent::Kind::Robot:
        return fall ? K::Fall : K::Other;
    case SessionEvent::Kind::Parameter:
        return K::Parameter;
    default:
        return K::Other;
    }
}

SessionTimeline readTimeline(SessionReader& reader, const ReplayClock& clock) {
    SessionTimeline timeline;
    timeline.start_s = clock.start_s();
    timeline.end_s = clock.end_s();
    const auto add = [&timeline](TimelineMark mark) {
        if (timeline.marks.size() >= kMaxTimelineMarks) {
            timeline.truncated = true;
            return;
        }
        timeline.marks.push_back(std::move(mark));
    };
    for (const StepStart& s : reader.stepStarts()) {
        add({TimelineMark::Kind::Step, clock.timeOfArrival(s.arrival_ns),
             "step " + std::to_string(s.step)});
    }
    // Events first, then placed: the clock reads samples, not inside the events' query.
    std::vector<SessionEvent> events;
    reader.forEachEvent([&](const SessionEvent& e) {
        if (events.size() < kMaxTimelineMarks) {
            events.push_back(e);
        } else {
            timeline.truncated = true;
        }
    });
    for (const SessionEvent& e : events) {
        add({timelineKindOf(e), clock.timeOfArrival(e.time_ns), e.text});
    }
    for (const SessionMarker& m : reader.markers()) {
        add({TimelineMark::Kind::Marker, clock.timeOfSessionTime(m.time_s), m.text});
    }
    std::stable_sort(timeline.marks.begin(), timeline.marks.end(),
                     [](const TimelineMark& a, const TimelineMark& b) { return a.t_s < b.t_s; });
    return timeline;
}

} // namespace zmp::session
