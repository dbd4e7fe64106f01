#pragma once
// The robot's 32-bit microsecond clock (sensor frames, docs/protocol.md) made 64-bit: a value
// more than 2^31 us below the previous one has wrapped.

#include <cstdint>
#include <optional>

namespace zmp::link {

class RobotClock {
public:
    /// The unwrapped time in us for the next timestamp received.
    std::int64_t unwrap(std::uint32_t timeUs);
    /// The robot restarted: its clock starts again.
    void reset() { last_.reset(); }

private:
    std::optional<std::int64_t> last_;
};

} // namespace zmp::link
