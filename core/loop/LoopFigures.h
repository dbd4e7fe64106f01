#pragma once
// What the loop says about itself besides the link's statistics, about twice a second while
// connected (BalanceLoop::figuresUpdated): its latency over the last 10 s and the robot's own
// status as the last sensor frame reported it.

#include "loop/LatencyWindow.h"

#include <QMetaType>

#include <cstdint>
#include <optional>

namespace zmp::loop {

struct LoopFigures {
    LatencySummary latency;
    /// link::StatusBit of the last sensor frame; none while the link is not established.
    std::optional<std::uint16_t> robotStatus;
};

} // namespace zmp::loop

Q_DECLARE_METATYPE(zmp::loop::LoopFigures)
