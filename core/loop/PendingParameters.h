#pragma once

#include "loop/ParameterSet.h"

#include <cstdint>
#include <span>
#include <vector>

namespace zmp::loop {

/// The operator's edits as a pending parameter set (issue 13): edits change only the pending
/// values; take() makes them one whole set to send; the running set is the one the loop reports
/// in force (BalanceLoop::parametersApplied), not the one sent. A refused value changes nothing.
class PendingParameters {
public:
    /// Where a parameter stands.
    enum class State {
        InForce, ///< pending = sent = running
        Pending, ///< edited, not sent yet
        Sent,    ///< sent, not yet reported in force (a step-boundary change waits for the step)
    };

    explicit PendingParameters(ParameterSet running);

    /// The set the loop last reported wholly in force.
    const ParameterSet& running() const { return running_; }
    /// The newest set sent (the running one until something is sent).
    const ParameterSet& sent() const { return sent_.empty() ? running_ : sent_.back(); }
    std::span<const double> values() const { return pending_; }
    double value(std::size_t index) const { return pending_.at(index); }
    const ParameterModel& model() const { return running_.model(); }

    /// Sets one pending value; throws ParameterError (with the range) and keeps the value it had
    /// when `value` is refused.
    void set(std::size_t index, double value);
    /// Sets every pending value (a preset, a session's estimate); all or nothing: throws
    /// ParameterError naming the first value refused.
    void setAll(std::vector<double> values);
    /// The pending values become the running ones again.
    void revert();

    State state(std::size_t index) const;
    /// Indices of the values edited and not sent.
    std::vector<std::size_t> changes() const;
    bool hasChanges() const { return !changes().empty(); }
    /// The pending values as a whole set with a version above every one sent; it counts as sent
    /// from now on.
    ParameterSet take();
    /// The loop reports `version` wholly in force: the newest set sent at or below it becomes
    /// the running one.
    void applied(std::uint32_t version);

private:
    ParameterSet running_;
    std::vector<ParameterSet> sent_; ///< sent and not yet reported in force, oldest first
    std::vector<double> pending_;
};

} // namespace zmp::loop
