#pragma once

#include "loop/ParameterSet.h"

#include <memory>
#include <mutex>

namespace zmp::loop {

/// Hands whole parameter sets from editors (GUI thread, zmpctl) to the loop thread. A set is
/// immutable and swapped as one pointer, so the loop never sees half of an edit.
class ParameterExchange {
public:
    explicit ParameterExchange(ParameterSet initial)
        : latest_(std::make_shared<const ParameterSet>(std::move(initial))) {}

    /// Any thread. A set older than the one held is ignored (returns false).
    bool publish(ParameterSet set) {
        auto next = std::make_shared<const ParameterSet>(std::move(set));
        std::lock_guard lock(mutex_);
        if (next->version() <= latest_->version()) {
            return false;
        }
        latest_ = std::move(next);
        return true;
    }

    /// Any thread: the newest set published.
    std::shared_ptr<const ParameterSet> latest() const {
        std::lock_guard lock(mutex_);
        return latest_;
    }

private:
    mutable std::mutex mutex_;
    std::shared_ptr<const ParameterSet> latest_;
};

} // namespace zmp::loop
