#pragma once

#include <cstdint>
#include <string>

namespace zmp::session {

/// Something that happened in a session besides the periodic samples: a state transition, a
/// parameter edit, a link event, an operator's action. Recorded in order with the samples.
struct SessionEvent {
    enum class Kind : std::uint8_t {
        State = 0,     ///< the loop's state changed; text names from -> to and the reason
        Parameter = 1, ///< a parameter set was applied; text is its JSON (name: value)
        Link = 2,      ///< connected, lost, reconnected, statistics
        Operator = 3,  ///< an operator's action (emergency stop, note)
        Robot = 4,     ///< reported by the robot (fall, error report)
        System = 5,    ///< the console's own conditions (the loop thread's scheduling)
    };
    std::int64_t time_ns = 0; ///< monotonic, on the same clock as LoopSample::arrival_ns
    std::uint64_t period = 0; ///< the loop period it happened in
    Kind kind = Kind::Operator;
    std::string text; ///< human-readable, UTF-8
};

/// The kind's name, as the CSV export and the event log show it.
constexpr const char* eventKindName(SessionEvent::Kind kind) {
    switch (kind) {
    case SessionEvent::Kind::State:
        return "state";
    case SessionEvent::Kind::Parameter:
        return "parameter";
    case SessionEvent::Kind::Link:
        return "link";
    case SessionEvent::Kind::Operator:
        return "operator";
    case SessionEvent::Kind::Robot:
        return "robot";
    case SessionEvent::Kind::System:
        return "system";
    }
    return "unknown";
}

} // namespace zmp::session
