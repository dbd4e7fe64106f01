#pragma once
// The servos' side of the board's pulses (docs/avr.md, "Servos"): each servo's pin edges, timed
// in the AVR's cycles, measured as a pulse width and read as the joint's target the way the
// firmware meant it (zmp_avr_board.h: 1 ms is the joint's lower limit, 2 ms its upper limit,
// linear in between). What the firmware computed is read back from the pulses alone.

#include "sim/ServoModel.h"

#include "robot/RobotDescription.h"

#include <array>
#include <cstdint>
#include <optional>

namespace zmp::sim::avr {

class ServoPulses {
public:
    /// `start`: the targets until a servo's first pulse (the twin's own).
    ServoPulses(const robot::RobotDescription& robot, std::uint32_t cpuHz,
                const JointVector& start);

    /// An edge of servo `joint`'s pin at `cycle`. Returns the targets when the pulse that ended
    /// was the frame's last servo's (the frame is complete).
    std::optional<JointVector> edge(std::size_t joint, bool level, std::uint64_t cycle);

    /// The joint's target for a pulse of `widthUs`.
    double targetRad(std::size_t joint, double widthUs) const;
    /// The last pulse measured on each servo, µs (0: none yet).
    const std::array<double, robot::kJointCount>& widthsUs() const { return widthsUs_; }
    /// Pulses outside 1-2 ms by more than the servo's tolerance: not taken.
    std::uint64_t refused() const { return refused_; }

private:
    std::array<double, robot::kJointCount> lowerRad_{};
    std::array<double, robot::kJointCount> upperRad_{};
    double cyclesPerUs_;
    JointVector targets_;
    std::array<std::uint64_t, robot::kJointCount> riseCycle_{};
    std::array<bool, robot::kJointCount> high_{};
    std::array<double, robot::kJointCount> widthsUs_{};
    std::uint64_t refused_ = 0;
};

} // namespace zmp::sim::avr
