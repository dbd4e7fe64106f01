#include "sim/avr/FirmwareCounters.h"

#include "sim/avr/ElfSymbol.h"

#include "zmp_avr_board.h"

#include <cstring>

namespace zmp::sim::avr {

namespace {

// avr-gcc's ELF puts the data space at 0x800000 (flash at 0).
constexpr std::uint32_t kDataSpace = 0x800000u;

template <class Stats> Stats readStats(const AvrMcu& mcu, std::uint16_t address) {
    // Only 32-bit counters: the AVR's layout (no padding, little-endian) is the PC's.
    static_assert(sizeof(Stats) % sizeof(std::uint32_t) == 0);
    const auto bytes = mcu.readData(address, sizeof(Stats));
    Stats stats;
    std::memcpy(&stats, bytes.data(), sizeof stats);
    return stats;
}

} // namespace

FirmwareCounterReader::FirmwareCounterReader(const std::filesystem::path& elf) {
    const auto value = elfSymbol(elf, ZMP_AVR_COUNTERS_SYMBOL);
    if (!value) {
        return;
    }
    if ((*value & 0xFF0000u) != kDataSpace) {
        throw AvrError(elf.string() + ": " ZMP_AVR_COUNTERS_SYMBOL " is not in the data space");
    }
    address_ = static_cast<std::uint16_t>(*value & 0xFFFFu);
}

std::optional<FirmwareCounters> FirmwareCounterReader::read(const AvrMcu& mcu) const {
    if (!address_) {
        return std::nullopt;
    }
    const auto table = mcu.readData(*address_, 2u * ZMP_AVR_COUNTERS_ADDRESSES);
    const auto addressAt = [&table](std::size_t i) {
        return static_cast<std::uint16_t>(table[2 * i] | (table[2 * i + 1] << 8));
    };
    FirmwareCounters c;
    c.auth = link::toAuthStats(readStats<zmp_auth_stats>(mcu, addressAt(0)));
    c.decoder = link::toDecoderStats(readStats<zmp_decoder_stats>(mcu, addressAt(1)));
    c.robot = readStats<zmp_robot_stats>(mcu, addressAt(2));
    return c;
}

} // namespace zmp::sim::avr
