#pragma once
// Disturbances for the in-process simulated robot at run time, from any thread (the console's
// disturbance panel): posted here, taken by the SimTransport on its own thread at the start of
// its next control period and applied then. Shared by the poster and the transport, so that
// either may go first.

#include "sim/Disturbance.h"

#include <mutex>
#include <vector>

namespace zmp::sim {

class DisturbanceInbox {
public:
    /// At most this many wait (a period takes them all; more than this is a stuck simulator).
    static constexpr std::size_t kCapacity = 64;

    /// Thread-safe. False (and nothing queued) when kCapacity are waiting already.
    bool post(const Disturbance& d);
    /// Thread-safe: everything posted so far, in order, and empties the inbox.
    std::vector<Disturbance> takeAll();

private:
    std::mutex mutex_;
    std::vector<Disturbance> pending_;
};

} // namespace zmp::sim
