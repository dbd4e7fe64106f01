#include "sim/avr/ServoPulses.h"

#include "zmp_avr_board.h"

#include <algorithm>
#include <cmath>

namespace zmp::sim::avr {

namespace {

constexpr double kMinUs = ZMP_AVR_PULSE_MIN_US;
constexpr double kMaxUs = ZMP_AVR_PULSE_MAX_US;
/// A servo takes pulses a little beyond its range (clamped); further out is not a servo pulse.
constexpr double kToleranceUs = 100;

/// The limits as the firmware has them: the wire's 1e-4 rad (firmware/boards/avr/CMakeLists.txt
/// rounds the description's limits so).
double wireRounded(double rad) {
    return std::round(rad * 1e4) / 1e4;
}

} // namespace

ServoPulses::ServoPulses(const robot::RobotDescription& robot, std::uint32_t cpuHz,
                         const JointVector& start)
    : cyclesPerUs_(cpuHz / 1e6)
    , targets_(start) {
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        lowerRad_[j] = wireRounded(robot.joints[j].limits.minRad);
        upperRad_[j] = wireRounded(robot.joints[j].limits.maxRad);
    }
}

double ServoPulses::targetRad(std::size_t joint, double widthUs) const {
    const double clamped = std::clamp(widthUs, kMinUs, kMaxUs);
    return lowerRad_[joint] +
           (clamped - kMinUs) / (kMaxUs - kMinUs) * (upperRad_[joint] - lowerRad_[joint]);
}

std::optional<JointVector> ServoPulses::edge(std::size_t joint, bool level, std::uint64_t cycle) {
    if (level) {
        high_[joint] = true;
        riseCycle_[joint] = cycle;
        return std::nullopt;
    }
    if (!high_[joint]) {
        return std::nullopt; // the pin set low at reset: no pulse ended
    }
    high_[joint] = false;
    const double widthUs = static_cast<double>(cycle - riseCycle_[joint]) / cyclesPerUs_;
    if (widthUs < kMinUs - kToleranceUs || widthUs > kMaxUs + kToleranceUs) {
        ++refused_;
    } else {
        widthsUs_[joint] = widthUs;
        targets_[joint] = targetRad(joint, widthUs);
    }
    if (joint + 1 == robot::kJointCount) {
        return targets_;
    }
    return std::nullopt;
}

} // namespace zmp::sim::avr
