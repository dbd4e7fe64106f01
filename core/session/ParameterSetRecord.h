#pragma once

#include <cstdint>
#include <string>

namespace zmp::session {

/// The whole parameter set in force in the balance loop from a period on, recorded each time
/// it changed: what a re-run configures its pipeline with. Its version is the one the samples
/// name (parameterVersion); a version's immediate changes come before its step-boundary ones,
/// so one version may be recorded twice, with different values.
struct ParameterSetRecord {
    std::uint64_t period = 0;  ///< the loop period from which these values are in force
    std::int64_t time_ns = 0;  ///< monotonic, the clock of LoopSample::arrival_ns
    std::uint32_t version = 0; ///< loop::ActiveParameters::version() then
    std::string parameters;    ///< JSON object, name: value, every parameter

    bool operator==(const ParameterSetRecord&) const = default;
};

} // namespace zmp::session
