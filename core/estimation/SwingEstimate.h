#pragma once

#include "gait/ParameterCheck.h"
#include "gait/ReferenceParameters.h"

#include <optional>
#include <span>

namespace zmp::estimation {

/// One ZMP sample of a swing (single support) phase, in the support foot's frame.
struct SwingSample {
    long long step; ///< which step (samples of one step need not be contiguous)
    double xZmp;    ///< m
};

/// Eqs. 9-10 over n steps, on the swing-phase ZMP normalised to [-1, 1] by X_S.
struct SwingEstimate {
    std::optional<double> alphaE; ///< eq. 9; nullopt when every step's range is zero
    double hE;                    ///< eq. 10
    int steps;                    ///< n
    int beyondXs;                 ///< samples beyond +-X_S (outside the sensors: suspicious)
};

/// X_S, the largest possible |X_ZMP| (the force sensors' x): 0.047 m on the paper's robot.
inline constexpr gait::ParameterRange kSensorReach{"xs", "sensor reach X_S", 0.001, 1.0, "m"};

/// alpha_e = sum_i (max_i + min_i) / (2 sum_i (max_i - min_i)) and
/// H_e = (sum_i (max_i - min_i) / n) / 2, max_i and min_i the extremes of step i's normalised
/// swing ZMP. Throws gait::ParameterError for a bad X_S, EstimationError for no samples or a
/// non-finite one.
SwingEstimate estimateSwing(std::span<const SwingSample> samples, double xs);

/// alpha and H of eqs. 7-8 whose proposed reference, measured in single support, gives `e`
/// (docs/reference.md): eq. 9 measures the shift as a fraction of the swing range, eq. 8 as a
/// fraction of B, so alpha = 2 alpha_e b (1 - 2/DSP) / B and H = H_e X_S / (b (1 - 2/DSP)).
/// Uses p's B, b and DSP. Throws EstimationError when alpha_e is undefined, B = 0 or DSP = 2.
struct AlphaH {
    double alpha;
    double h;
};
AlphaH referenceEquivalent(const SwingEstimate& e, const gait::ReferenceParameters& p, double xs);

} // namespace zmp::estimation
