#pragma once
// The one clock of the link: monotonic, in nanoseconds. Bytes are stamped with it on arrival,
// and every age, round trip and jitter of the link statistics is measured on it.

#include <chrono>
#include <cstdint>

namespace zmp::link {

inline std::int64_t monotonicNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace zmp::link
