#include "link/RobotClock.h"

namespace zmp::link {

std::int64_t RobotClock::unwrap(std::uint32_t timeUs) {
    constexpr std::int64_t kRange = std::int64_t{1} << 32;
    if (!last_) {
        last_ = timeUs;
        return *last_;
    }
    // The step from the previous value, taken modulo 2^32 into [-2^31, 2^31).
    std::int64_t step = static_cast<std::int64_t>(timeUs) - (*last_ % kRange);
    if (step < -(kRange / 2)) {
        step += kRange;
    } else if (step >= kRange / 2) {
        step -= kRange;
    }
    *last_ += step;
    return *last_;
}

} // namespace zmp::link
