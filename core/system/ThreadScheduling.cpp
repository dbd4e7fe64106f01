#include "system/ThreadScheduling.h"

#include <pthread.h>
#include <sched.h>

#include <cerrno>
#include <cstring>

namespace zmp::system {

ThreadScheduling requestRealtimeScheduling(int priority, const std::string& who) {
    ThreadScheduling result;
    if (priority <= 0) {
        result.description = who + " runs at normal priority (no real-time priority asked)";
        return result;
    }
    const int highest = sched_get_priority_max(SCHED_FIFO);
    if (priority > highest) {
        priority = highest;
    }
    sched_param parameters{};
    parameters.sched_priority = priority;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &parameters);
    if (error != 0) {
        result.description =
            who + " runs at normal priority: real-time priority " + std::to_string(priority) +
            " (SCHED_FIFO) was refused (" + std::strerror(error) +
            "; it needs CAP_SYS_NICE or 'ulimit -r' of at least " + std::to_string(priority) + ")";
        return result;
    }
    result.realtime = true;
    result.priority = priority;
    result.description =
        who + " runs at real-time priority " + std::to_string(priority) + " (SCHED_FIFO)";
    return result;
}

} // namespace zmp::system
