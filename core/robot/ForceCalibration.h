#pragma once
// ADC counts to newtons for the 8 force sensors: F = gain · (counts − offset), never negative.

#include "robot/RobotDescription.h"

#include <array>

namespace zmp::robot {

/// One value per force sensor, channels l0..l3 then r0..r3 (counts or newtons).
using SensorValues = std::array<double, kSensorCount>;

class ForceCalibration {
public:
    explicit ForceCalibration(const RobotDescription& description);

    /// A pad cannot pull: a reading below its no-load offset (noise) is 0 N.
    double toNewtons(std::size_t sensor, double counts) const;
    void toNewtons(const SensorValues& counts, SensorValues& newtons) const;

    /// The largest reading the ADC gives (2^bits − 1).
    double maxCounts() const { return maxCounts_; }

private:
    std::array<SensorCalibration, kSensorCount> calibration_;
    double maxCounts_;
};

} // namespace zmp::robot
