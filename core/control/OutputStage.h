#pragma once

#include <limits>

namespace zmp::control {

/// How a correction is shared (paper, section V: 50 % to the torso, 50 % to the ankle, the
/// ankle's share divided by 2.76 from a two-link planar model). Plain parameters here; the
/// robot description fills them.
struct CorrectionSplit {
    double torsoFraction = 0.5;
    double ankleFraction = 0.5;
    double ankleDivisor = 2.76;
};

/// A joint's allowed range, radians.
struct JointRange {
    double min_rad = -std::numeric_limits<double>::infinity();
    double max_rad = std::numeric_limits<double>::infinity();
};

struct OutputStageConfig {
    double maxCorrection_rad = std::numeric_limits<double>::infinity(); ///< saturation
    double maxRate_rad_per_s = std::numeric_limits<double>::infinity(); ///< rate limit
    CorrectionSplit split;
    JointRange torso;
    JointRange ankle;
};

/// One period's output: the joint angles to command and what the stage had to do.
struct JointCorrection {
    double correction_rad = 0.0; ///< after saturation and rate limit
    double torso_rad = 0.0;      ///< designed torso angle + its share, within its range
    double ankle_rad = 0.0;      ///< designed ankle angle + its share, within its range
    bool saturated = false;
    bool rateLimited = false;
    bool torsoClamped = false;
    bool ankleClamped = false;
    bool rejected = false; ///< the controller gave a non-finite value; the last one was held
};

/// From the controller's correction c to joint commands, in this order:
/// saturation |c| <= maxCorrection; rate limit |c - c_prev| <= maxRate * period;
/// split torso += torsoFraction c, ankle += ankleFraction c / ankleDivisor; each joint clamped
/// to its range. The rate limit starts from 0 after reset(), so a walk's first corrections ramp.
class OutputStage {
public:
    /// Throws InputError naming the parameter when one is out of its range.
    explicit OutputStage(const OutputStageConfig& config);

    JointCorrection apply(double correction_rad, double period_s, double designedTorso_rad,
                          double designedAnkle_rad);
    void reset() { previous_ = 0.0; }

    const OutputStageConfig& config() const { return config_; }

private:
    OutputStageConfig config_;
    double previous_ = 0.0;
};

} // namespace zmp::control
