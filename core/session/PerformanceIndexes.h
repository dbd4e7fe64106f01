#pragma once

#include "session/LoopSample.h"
#include "session/SessionMetadata.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace zmp::session {

/// X_S of the paper's robot: the x of its force sensors, the largest possible X_ZMP (eq. 12's
/// normaliser). Another robot's comes from its description.
inline constexpr double kPaperSensorX_m = 0.047;

/// X_S of a recorded session: its metadata's sensor_x_m, else the paper's robot's; none when
/// the metadata's is not a positive length (then nothing normalised by X_S is computed, never
/// with another X_S). The one reading of that key (the summary, the metrics, the estimates).
std::optional<double> recordedSensorX(const SessionMetadata& metadata);

/// One finished step's performance indexes (eqs. 12-13 before the mean over steps).
struct StepIndexes {
    int step = 0;            ///< the gait's step number k
    std::size_t samples = 0; ///< n, the samples of the step that were counted
    double xnRms = 0;        ///< sqrt(mean((X_ZMP - X_ZMP_ref)^2)) / X_S, no unit
    double nmRms_deg = 0;    ///< sqrt(mean(theta_torso^2)), degrees
};

/// A walk's indexes: every finished step and the means over them (eqs. 12-13).
struct WalkIndexes {
    std::vector<StepIndexes> steps;
    double xnRms = 0;     ///< XN_RMS, eq. 12; NaN when no step finished
    double nmRms_deg = 0; ///< NM_RMS in degrees, eq. 13; NaN when no step finished
};

/// A walk's indexes from its finished steps: the means over them (eqs. 12-13), NaN for none.
WalkIndexes walkIndexes(std::vector<StepIndexes> steps);

/// True for the loop states whose samples belong to a walk (walking, and stopping, which
/// finishes the step in progress). The paper's indexes are over the steps of a walk, so standing
/// and holding samples are left out. *Our choice*: the paper does not say which samples count.
bool isWalkingState(LoopState state);

/// Eqs. 12-13 as a stream: feed samples in order; a step finishes when the step number changes,
/// when a sample outside the walk arrives (isWalkingState), or at finish(). Usable by the live
/// loop: no allocation per sample, O(1) per sample.
class PerformanceAccumulator {
public:
    explicit PerformanceAccumulator(double sensorX_m = kPaperSensorX_m);

    /// Counts a loop sample (X_ZMP - X_ZMP_ref and theta_torso) when it belongs to the walk.
    /// Returns the step this sample finished, if any.
    std::optional<StepIndexes> add(const LoopSample& sample);

    /// Counts one walking sample of step `step`: the ZMP error in metres, the torso pitch in
    /// radians. Returns the step this sample finished, if any (the previous one, when `step`
    /// differs from it).
    std::optional<StepIndexes> add(int step, double zmpError_m, double thetaTorso_rad);

    /// Finishes the step in progress (the walk ended); returns it when it had samples.
    std::optional<StepIndexes> finish();

    /// Every step finished so far and the means over them (the step in progress is left out).
    WalkIndexes walk() const;

    double sensorX_m() const { return sensorX_m_; }

private:
    double sensorX_m_;
    bool open_ = false; // a step is in progress
    int step_ = 0;
    std::size_t count_ = 0;
    double sumErrorSquared_ = 0;
    double sumThetaSquared_ = 0;
    std::vector<StepIndexes> finished_;
};

/// Eqs. 12-13 over a recorded range: the same as feeding every sample to a
/// PerformanceAccumulator and finishing it (the range's last step counts as finished).
WalkIndexes performanceIndexes(std::span<const LoopSample> samples,
                               double sensorX_m = kPaperSensorX_m);

} // namespace zmp::session
