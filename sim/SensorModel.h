#pragma once
// The force sensors as the board reads them (docs/simulator.md, "Force sensors"): the pad's true
// normal force, plus white noise, plus vibration picked up in motion, plus each channel's offset
// drift, through the ADC of the description's calibration (counts = N / gain + offset, rounded,
// clamped to the ADC's range). Seeded: the same seed gives the same readings.

#include "sim/NoiseSource.h"
#include "sim/SimConfig.h"

#include "robot/RobotDescription.h"

#include <array>
#include <cstdint>

namespace zmp::sim {

using PadForces = std::array<double, robot::kSensorCount>;        ///< N, sensor order
using AdcCounts = std::array<std::uint16_t, robot::kSensorCount>; ///< raw readings

class SensorModel {
public:
    SensorModel(const robot::RobotDescription& robot, const SensorConfig& config,
                std::uint64_t seed);

    /// One reading of the 8 channels. `jointSpeedSumRadS` (Σ |q̇| of the servos) scales the
    /// vibration noise.
    AdcCounts sample(const PadForces& forcesN, double jointSpeedSumRadS);

    /// The "extra sensor noise" disturbance, standard deviation in newtons (0: none).
    void setExtraNoise(double sigmaN) { config_.extraNoiseN = sigmaN; }
    const SensorConfig& config() const { return config_; }

    /// Each channel's offset drift, counts (drawn once from the seed).
    const PadForces& offsetDriftCounts() const { return offsetDrift_; }

private:
    std::array<robot::SensorCalibration, robot::kSensorCount> calibration_;
    std::uint32_t maxCounts_;
    SensorConfig config_;
    NoiseSource noise_;
    PadForces offsetDrift_{};
};

} // namespace zmp::sim
