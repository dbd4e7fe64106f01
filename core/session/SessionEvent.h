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
    };
    std::int64_t time_ns = 0; ///< monotonic, on the same clock as LoopSample::arrival_ns
    std::uint64_t period = 0; ///< the loop period it happened in
    Kind kind = Kind::Operator;
    std::string text; ///< human-readable, UTF-8
};

} // namespace zmp::session
