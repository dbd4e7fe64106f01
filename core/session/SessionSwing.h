#pragma once

#include "estimation/SwingEstimate.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace zmp::session {

class SessionReader;

/// What eqs. 9-10 and the H law (eq. 11's form) take from a recorded walk: the measured X_ZMP of
/// its single-support periods, by step, and the swing time T_s those periods walked with.
struct SessionSwing {
    std::vector<estimation::SwingSample> samples; ///< single support, in order
    /// The distinct swing times (s) in force over those samples, in the order they came; one for
    /// a walk at one T_s, none when the file does not say (no parameters recorded).
    std::vector<double> swingTimes_s;
    /// Single-support samples with no X_ZMP (NaN: nothing loaded the feet), left out.
    std::size_t unmeasured = 0;
    std::optional<double> sensorX_m; ///< recordedSensorX: none when the metadata's is no length
};

/// Reads a session's swing phases (bounded by the file: one SwingSample a single-support
/// period). Throws SessionError as SessionReader does.
SessionSwing readSessionSwing(SessionReader& reader);

/// Eqs. 9-10 over one session's swing phases, normalised by `sensorX_m`. Throws as
/// estimation::estimateSwing does (no samples: EstimationError).
estimation::SwingEstimate estimateSession(const SessionSwing& swing, double sensorX_m);

/// Sums eqs. 9-10 over the steps of several sessions together (each step normalised by its own
/// session's X_S): the pooled alpha_e and H_e, n the steps of them all. Add sessions, then
/// estimate().
class PooledSwingEstimate {
public:
    void add(const SessionSwing& swing, double sensorX_m);
    /// Throws EstimationError when no session added a sample.
    estimation::SwingEstimate estimate() const;

private:
    std::vector<estimation::SwingSample> normalised_; ///< x / X_S, steps numbered apart
    long long sessions_ = 0;
};

} // namespace zmp::session
