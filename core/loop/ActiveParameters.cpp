#include "loop/ActiveParameters.h"

#include <algorithm>

namespace zmp::loop {

ActiveParameters::ActiveParameters(std::shared_ptr<const ParameterSet> initial)
    : target_(std::move(initial))
    , values_(target_->values().begin(), target_->values().end())
    , version_(target_->version()) {}

ActiveParameters::Change ActiveParameters::offer(const std::shared_ptr<const ParameterSet>& latest,
                                                 bool atBoundary) {
    Change change;
    if (!latest || latest == target_ || latest->version() <= target_->version()) {
        return change;
    }
    target_ = latest;
    change.version = latest->version();
    const auto specs = model().specs();
    deferred_.clear();
    for (std::size_t i = 0; i < values_.size(); ++i) {
        const double wanted = latest->value(i);
        if (wanted == values_[i]) {
            continue;
        }
        if (atBoundary || specs[i].effect == Effect::Immediate) {
            values_[i] = wanted;
            change.applied.push_back(i);
        } else {
            deferred_.push_back(i);
            change.deferred.push_back(i);
        }
    }
    if (deferred_.empty()) {
        version_ = latest->version();
    }
    return change;
}

std::vector<std::size_t> ActiveParameters::stepBoundary() {
    std::vector<std::size_t> applied;
    applied.swap(deferred_);
    for (std::size_t i : applied) {
        values_[i] = target_->value(i);
    }
    version_ = target_->version();
    return applied;
}

const std::string& ActiveParameters::choice(const char* name) const {
    return model().choice(values_, name);
}

} // namespace zmp::loop
