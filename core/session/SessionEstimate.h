#pragma once

#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"
#include "estimation/SwingEstimate.h"
#include "session/SessionSwing.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace zmp::session {

class SessionReader;

/// Thrown when a session does not say its sensor reach X_S (its metadata's sensor_x_m is no
/// length) and none was given: the caller says how to give one.
class UnknownSensorReach : public estimation::EstimationError {
public:
    using estimation::EstimationError::EstimationError;
};

/// α_e and H_e (eqs. 9-10) of one recorded walk, and what they rest on: the one estimate of a
/// session that `zmpctl session estimate`, `zmpctl hlaw --session` and the console all make.
struct SessionEstimate {
    std::string path;
    SessionSwing swing;   ///< the single-support samples and the swing times in force
    double sensorX_m = 0; ///< the X_S the ZMP was normalised by
    estimation::SwingEstimate estimate{};

    /// The walk's swing time T_s, when it walked at one.
    std::optional<double> swingTime_s() const;
    /// Why H_e is no amplitude (outside [0, 1]: the measured ZMP left the foot), or "".
    std::string hProblem() const;
    /// Why this walk is no point (T_s, H_e) of the H law (no swing time recorded, several, an
    /// H_e outside [0, 1]), or "".
    std::string hLawExclusion() const;
    /// What the user should know of the numbers: samples with no ZMP left out, samples beyond
    /// +-X_S. Each a sentence without the file's name.
    std::vector<std::string> warnings() const;
};

/// Reads `reader`'s swing phases and estimates α_e and H_e. X_S: `sensorX_m` when given, else
/// the session's own. Throws SessionError as the reader does, UnknownSensorReach, EstimationError
/// for a session with no single-support sample of a walk, gait::ParameterError for an X_S out of
/// range.
SessionEstimate estimateRecordedWalk(SessionReader& reader, std::optional<double> sensorX_m = {});

/// The (T_s, H_e) points of the H law among `estimates` (each one with no hLawExclusion()), in
/// their order, and the indexes of the ones used.
struct HLawPoints {
    std::vector<estimation::HPoint> points;
    std::vector<std::size_t> used; ///< index in `estimates` of each point
};
HLawPoints hLawPoints(std::span<const SessionEstimate* const> estimates);

} // namespace zmp::session
