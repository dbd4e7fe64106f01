#pragma once
// Waiting with sub-millisecond timeouts (poll's are whole milliseconds).

#include <poll.h>

namespace zmp::sim {

/// ppoll with a timeout in seconds (negative: 0). Returns as ppoll; EINTR gives -1.
int waitForEvents(pollfd* fds, nfds_t count, double timeoutS);
/// Sleeps for `seconds` unless a signal comes first.
void sleepFor(double seconds);

} // namespace zmp::sim
