#include "sim/DisturbanceInbox.h"

#include <utility>

namespace zmp::sim {

bool DisturbanceInbox::post(const Disturbance& d) {
    const std::lock_guard lock(mutex_);
    if (pending_.size() >= kCapacity) {
        return false;
    }
    pending_.push_back(d);
    return true;
}

std::vector<Disturbance> DisturbanceInbox::takeAll() {
    const std::lock_guard lock(mutex_);
    return std::exchange(pending_, {});
}

} // namespace zmp::sim
