#pragma once

#include "loop/ParameterSet.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace zmp::loop {

/// The parameter values in force in the loop (loop thread only). A newly offered set's
/// Effect::Immediate changes apply at once; its Effect::NextStep changes wait for the next step
/// boundary (ParameterSpec::effect), so the reference never jumps under a loaded foot.
class ActiveParameters {
public:
    explicit ActiveParameters(std::shared_ptr<const ParameterSet> initial);

    struct Change {
        std::uint32_t version = 0;         ///< the offered set's version
        std::vector<std::size_t> applied;  ///< indices now in force
        std::vector<std::size_t> deferred; ///< indices waiting for the next step boundary
        bool empty() const { return applied.empty() && deferred.empty(); }
    };

    /// Offer the newest set (cheap when it is the one already offered). When `atBoundary`, the
    /// step-boundary changes apply at once too (standing, or between steps).
    Change offer(const std::shared_ptr<const ParameterSet>& latest, bool atBoundary);
    /// A step boundary: every deferred change applies now. Returns the indices applied.
    std::vector<std::size_t> stepBoundary();

    double value(std::size_t index) const { return values_.at(index); }
    double value(const char* name) const { return values_.at(model().indexOf(name)); }
    const std::string& choice(const char* name) const;
    /// Every value in force, in the model's order.
    std::span<const double> values() const { return values_; }
    /// The newest offered version whose every change is in force.
    std::uint32_t version() const { return version_; }
    bool pending() const { return !deferred_.empty(); }
    const ParameterModel& model() const { return target_->model(); }
    const ParameterSet& target() const { return *target_; }
    /// The values in force as JSON (parametersJson), for the recording.
    std::string toJson() const { return parametersJson(model(), values_); }

private:
    std::shared_ptr<const ParameterSet> target_;
    std::vector<double> values_;
    std::vector<std::size_t> deferred_;
    std::uint32_t version_ = 0;
};

} // namespace zmp::loop
