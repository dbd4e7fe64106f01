#include "robot/ForceCalibration.h"

#include <algorithm>

namespace zmp::robot {

ForceCalibration::ForceCalibration(const RobotDescription& description)
    : maxCounts_(static_cast<double>(description.sensing.maxCounts())) {
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        calibration_[i] = description.sensors[i].calibration;
    }
}

double ForceCalibration::toNewtons(std::size_t sensor, double counts) const {
    const SensorCalibration& c = calibration_[sensor];
    return std::max(0.0, c.gainNPerCount * (counts - c.offsetCounts));
}

void ForceCalibration::toNewtons(const SensorValues& counts, SensorValues& newtons) const {
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        newtons[i] = toNewtons(i, counts[i]);
    }
}

} // namespace zmp::robot
