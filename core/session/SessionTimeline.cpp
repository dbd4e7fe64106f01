#include "session/SessionTimeline.h"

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

SessionTimeline readTimeline(SessionReader& reader) {
    SessionTimeline timeline;
    const std::int64_t origin = reader.timeOrigin_ns();
    const auto sessionTime = [origin](std::int64_t ns) {
        return static_cast<double>(ns - origin) / 1e9;
    };
    if (const auto span = reader.sampleSpan()) {
        timeline.start_s = sessionTime(span->first.arrival_ns);
        timeline.end_s = sessionTime(span->second.arrival_ns);
    }
    const auto add = [&timeline](TimelineMark mark) {
        if (timeline.marks.size() >= kMaxTimelineMarks) {
            timeline.truncated = true;
            return;
        }
        timeline.marks.push_back(std::move(mark));
    };
    for (const StepStart& s : reader.stepStarts()) {
        add({TimelineMark::Kind::Step, sessionTime(s.arrival_ns),
             "step " + std::to_string(s.step)});
    }
    reader.forEachEvent([&](const SessionEvent& e) {
        add({timelineKindOf(e), sessionTime(e.time_ns), e.text});
    });
    for (const SessionMarker& m : reader.markers()) {
        add({TimelineMark::Kind::Marker, m.time_s, m.text});
    }
    std::stable_sort(timeline.marks.begin(), timeline.marks.end(),
                     [](const TimelineMark& a, const TimelineMark& b) { return a.t_s < b.t_s; });
    return timeline;
}

} // namespace zmp::session
