#pragma once
// A symbol's value in an ELF file's symbol table (ELF32, little-endian, as avr-gcc writes it):
// where the firmware keeps what the harness reads from its RAM (zmp_avr_board.h,
// ZMP_AVR_COUNTERS_SYMBOL). simavr keeps only code symbols, so the table is read here.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

namespace zmp::sim::avr {

/// The value of the symbol `name`, none when the table has no such symbol. Throws AvrError when
/// the file cannot be read or is no ELF32 little-endian file (every offset is checked against
/// the file's size, which may not exceed 64 MiB).
std::optional<std::uint32_t> elfSymbol(const std::filesystem::path& elf, std::string_view name);

} // namespace zmp::sim::avr
