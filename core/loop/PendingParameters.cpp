#include "loop/PendingParameters.h"

namespace zmp::loop {

PendingParameters::PendingParameters(ParameterSet running)
    : running_(std::move(running))
    , pending_(running_.values().begin(), running_.values().end()) {}

void PendingParameters::set(std::size_t index, double value) {
    model().check(index, value);
    pending_.at(index) = value;
}

void PendingParameters::setAll(std::vector<double> values) {
    // withValues checks the count and every value before anything changes.
    const ParameterSet checked = running_.withValues(std::move(values));
    pending_.assign(checked.values().begin(), checked.values().end());
}

void PendingParameters::revert() {
    pending_.assign(running_.values().begin(), running_.values().end());
}

PendingParameters::State PendingParameters::state(std::size_t index) const {
    if (pending_.at(index) != sent().value(index)) {
        return State::Pending;
    }
    return sent().value(index) != running_.value(index) ? State::Sent : State::InForce;
}

std::vector<std::size_t> PendingParameters::changes() const {
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
        if (pending_[i] != sent().value(i)) {
            changed.push_back(i);
        }
    }
    return changed;
}

ParameterSet PendingParameters::take() {
    sent_.push_back(sent().withValues(pending_));
    return sent_.back();
}

void PendingParameters::applied(std::uint32_t version) {
    auto inForce = sent_.end();
    for (auto it = sent_.begin(); it != sent_.end(); ++it) {
        if (it->version() <= version) {
            inForce = it;
        }
    }
    if (inForce != sent_.end()) {
        running_ = *inForce;
        sent_.erase(sent_.begin(), inForce + 1);
    }
}

} // namespace zmp::loop
