#include "sim/SensorModel.h"

#include <algorithm>
#include <cmath>

namespace zmp::sim {

namespace {

std::uint16_t toAdc(double counts, std::uint32_t maxCounts) {
    const double clamped = std::clamp(std::round(counts), 0.0, static_cast<double>(maxCounts));
    return static_cast<std::uint16_t>(clamped);
}

} // namespace

SensorModel::SensorModel(const robot::RobotDescription& robot, const SensorConfig& config,
                         std::uint64_t seed)
    : maxCounts_(std::min<std::uint32_t>(robot.sensing.maxCounts(), 0xFFFF))
    , config_(config)
    , noise_(seed) {
    for (std::size_t i = 0; i < robot::kSensorCount; ++i) {
        calibration_[i] = robot.sensors[i].calibration;
        offsetDrift_[i] = noise_.uniform(-config.offsetSpreadCounts, config.offsetSpreadCounts);
    }
}

AdcCounts SensorModel::sample(const PadForces& forcesN, double jointSpeedSumRadS) {
    // Independent sources add in variance.
    const double vibration = config_.vibrationNPerRadS * jointSpeedSumRadS;
    const double sigma = std::sqrt(config_.noiseN * config_.noiseN + vibration * vibration +
                                   config_.extraNoiseN * config_.extraNoiseN);
    AdcCounts counts{};
    for (std::size_t i = 0; i < robot::kSensorCount; ++i) {
        const double force = forcesN[i] + (sigma > 0 ? sigma * noise_.normal() : 0.0);
        const robot::SensorCalibration& c = calibration_[i];
        counts[i] = toAdc(force / c.gainNPerCount + c.offsetCounts + offsetDrift_[i], maxCounts_);
    }
    return counts;
}

} // namespace zmp::sim
