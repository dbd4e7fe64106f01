#include "control/OutputStage.h"

#include "control/Errors.h"
#include "control/TextInput.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace zmp::control {

namespace {

void requirePositive(double value, const char* name) {
    if (!(value > 0)) {
        throw InputError(std::string("output stage: ") + name + " must be > 0, got " +
                         formatExact(value));
    }
}

void requireFinite(double value, const char* name) {
    if (!std::isfinite(value)) {
        throw InputError(std::string("output stage: ") + name + " must be a finite number");
    }
}

void requireRange(const JointRange& range, const char* name) {
    if (std::isnan(range.min_rad) || std::isnan(range.max_rad) ||
        !(range.min_rad <= range.max_rad)) {
        throw InputError(std::string("output stage: ") + name +
                         " range has min above max (or NaN)");
    }
}

struct Clamped {
    double value;
    bool clamped;
};

Clamped clampTo(double value, double lo, double hi) {
    const double c = std::clamp(value, lo, hi);
    return {c, c != value};
}

} // namespace

OutputStage::OutputStage(const OutputStageConfig& config)
    : config_(config) {
    requirePositive(config_.maxCorrection_rad, "the saturation (rad)");
    requirePositive(config_.maxRate_rad_per_s, "the rate limit (rad/s)");
    requireFinite(config_.split.torsoFraction, "the torso fraction");
    requireFinite(config_.split.ankleFraction, "the ankle fraction");
    requireFinite(config_.split.ankleDivisor, "the ankle divisor");
    if (config_.split.ankleDivisor == 0.0) {
        throw InputError("output stage: the ankle divisor must not be 0");
    }
    requireRange(config_.torso, "the torso joint's");
    requireRange(config_.ankle, "the ankle joint's");
}

JointCorrection OutputStage::apply(double correction_rad, double period_s, double designedTorso_rad,
                                   double designedAnkle_rad) {
    JointCorrection out;
    double c = correction_rad;
    if (!std::isfinite(c)) {
        out.rejected = true;
        c = previous_;
    }
    const Clamped saturated = clampTo(c, -config_.maxCorrection_rad, config_.maxCorrection_rad);
    out.saturated = saturated.clamped;
    // No rate limit: an infinite step (inf * 0 would be NaN for a zero period).
    const double step = std::isinf(config_.maxRate_rad_per_s)
                            ? config_.maxRate_rad_per_s
                            : config_.maxRate_rad_per_s * std::max(period_s, 0.0);
    const Clamped limited = clampTo(saturated.value, previous_ - step, previous_ + step);
    out.rateLimited = limited.clamped;
    out.correction_rad = limited.value;
    previous_ = limited.value;

    const CorrectionSplit& split = config_.split;
    const Clamped torso = clampTo(designedTorso_rad + split.torsoFraction * out.correction_rad,
                                  config_.torso.min_rad, config_.torso.max_rad);
    const Clamped ankle =
        clampTo(designedAnkle_rad + split.ankleFraction * out.correction_rad / split.ankleDivisor,
                config_.ankle.min_rad, config_.ankle.max_rad);
    out.torso_rad = torso.value;
    out.torsoClamped = torso.clamped;
    out.ankle_rad = ankle.value;
    out.ankleClamped = ankle.clamped;
    return out;
}

} // namespace zmp::control
