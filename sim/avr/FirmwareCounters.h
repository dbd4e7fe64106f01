#pragma once
// The firmware's own counters read from the AVR's RAM (docs/avr.md, "Counters"): the frames its
// authenticator rejected by reason, its decoder's counts, the robot's. Where they live is the
// firmware's ZMP_AVR_COUNTERS_SYMBOL (zmp_avr_board.h), found in the ELF's symbol table.

#include "sim/avr/AvrMcu.h"

#include "link/Authenticator.h"
#include "link/Decoder.h"

#include <zmp_robot.h>

#include <cstdint>
#include <filesystem>
#include <optional>

namespace zmp::sim::avr {

struct FirmwareCounters {
    link::AuthStats auth;
    link::DecoderStats decoder;
    zmp_robot_stats robot{};
};

class FirmwareCounterReader {
public:
    /// Finds the counters' symbol in `elf` (the firmware `mcu` runs). Throws AvrError when the
    /// ELF cannot be read, or places the symbol outside the data space.
    explicit FirmwareCounterReader(const std::filesystem::path& elf);

    /// False: the firmware does not publish its counters (an older or other firmware).
    [[nodiscard]] bool available() const { return address_.has_value(); }
    /// The counters now. Throws AvrError when an address the firmware gives is beyond its RAM.
    [[nodiscard]] std::optional<FirmwareCounters> read(const AvrMcu& mcu) const;

private:
    std::optional<std::uint16_t> address_; ///< of the three addresses, in the data space
};

} // namespace zmp::sim::avr
