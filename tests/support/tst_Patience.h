#pragma once
// How long a test waits for something that must happen: a failsafe against a hang, never a
// measure of speed. Generous, because the suite must pass on a loaded machine and under
// AddressSanitizer (ten times slower); a test that needs a figure of speed is a benchmark.

namespace zmp::test {

/// For an event that follows from the test's own actions (a frame, a state, a walk's end).
inline constexpr int kPatienceMs = 120'000;

} // namespace zmp::test
