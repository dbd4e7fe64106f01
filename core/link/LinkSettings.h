#pragma once
// The console side's timing (docs/protocol.md, "Timing").

#include "link/Authenticator.h"

#include <chrono>
#include <cstdint>
#include <optional>

namespace zmp::link {

struct LinkSettings {
    /// The robot's sensor frame period, until its HELLO tells its own.
    std::chrono::microseconds period{10000};
    /// Link loss after this many periods without a valid sensor frame ...
    int watchdogPeriods = 3;
    /// ... or after this time when not zero, whatever the period.
    std::chrono::microseconds watchdogTimeout{0};
    std::chrono::milliseconds helloInterval{500};
    std::chrono::milliseconds heartbeatInterval{250};
    /// The robot accepted: 0 for any.
    std::uint32_t expectedRobotId = 0;
    /// The link's key: every frame tagged and checked (docs/protocol.md, "Authentication").
    /// None: the bench's unauthenticated link, which a keyed robot refuses.
    std::optional<LinkKey> key;
};

} // namespace zmp::link
