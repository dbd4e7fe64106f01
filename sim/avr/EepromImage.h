#pragma once
// The board's EEPROM as programming it would leave it (docs/avr.md, "Key";
// firmware/boards/avr/zmp_avr_board.h's layout): erased, or the link's key with a fresh seed
// for the nonces and a boot count of zero.

#include "link/Authenticator.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace zmp::sim::avr {

/// The image from address 0 (the rest of the EEPROM stays erased). The seed is drawn from the
/// system's random source, as a programmer would for each board.
std::vector<std::uint8_t> eepromImage(const std::optional<link::LinkKey>& key);

} // namespace zmp::sim::avr
