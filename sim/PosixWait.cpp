#include "sim/PosixWait.h"

#include <cmath>
#include <ctime>

namespace zmp::sim {

namespace {

timespec toTimespec(double seconds) {
    if (!(seconds > 0)) {
        return {0, 0};
    }
    const double whole = std::floor(seconds);
    return {static_cast<time_t>(whole), static_cast<long>((seconds - whole) * 1e9)};
}

} // namespace

int waitForEvents(pollfd* fds, nfds_t count, double timeoutS) {
    const timespec t = toTimespec(timeoutS);
    return ppoll(fds, count, &t, nullptr);
}

void sleepFor(double seconds) {
    const timespec t = toTimespec(seconds);
    nanosleep(&t, nullptr);
}

} // namespace zmp::sim
