#pragma once
// Between the C++ messages (SI units) and the C99 codec's wire structs (docs/protocol.md).

#include "link/Messages.h"

#include <zmp_wire.h>

#include <cstdint>

namespace zmp::link::wire {

/// rad -> 1e-4 rad; throws std::invalid_argument naming `what` when not finite or beyond
/// +-kMaxWireAngleRad (a joint command must never be silently clipped).
std::int16_t angleToWire(double radians, std::string_view what);
double angleFromWire(std::int16_t units);

/// Throws std::invalid_argument for what the wire cannot carry (an angle out of range).
zmp_message toWire(const Message& message, std::uint16_t seq);
Frame fromWire(const zmp_message& message);

} // namespace zmp::link::wire
