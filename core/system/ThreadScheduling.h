#pragma once

#include <string>

namespace zmp::system {

/// What the calling thread's scheduling became.
struct ThreadScheduling {
    bool realtime = false;   ///< SCHED_FIFO granted
    int priority = 0;        ///< its SCHED_FIFO priority when realtime
    std::string description; ///< for the event log and the recording
};

/// Asks for SCHED_FIFO at `priority` (1..99) for the calling thread, so that it is not
/// preempted by the rest of the machine: the balance loop between a sensor frame's arrival and
/// its command, the simulated robot between its periods (docs/performance.md). Needs
/// CAP_SYS_NICE or an RLIMIT_RTPRIO of at least `priority`; refused, the thread stays as it was
/// and the description says why. `priority` 0: nothing asked, normal scheduling. `who` names
/// the thread in the description ("the balance loop").
ThreadScheduling requestRealtimeScheduling(int priority, const std::string& who);

} // namespace zmp::system
