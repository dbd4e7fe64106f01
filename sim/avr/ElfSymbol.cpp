#include "sim/avr/ElfSymbol.h"

#include "sim/avr/AvrMcu.h"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace zmp::sim::avr {

namespace {

constexpr std::uintmax_t kMaxElfBytes = 64u << 20;

template <class T>
T at(const std::vector<char>& bytes, std::uint64_t offset, const std::filesystem::path& elf) {
    if (offset > bytes.size() || bytes.size() - offset < sizeof(T)) {
        throw AvrError(elf.string() + ": truncated ELF file (offset " + std::to_string(offset) +
                       " beyond its " + std::to_string(bytes.size()) + " bytes)");
    }
    T value;
    std::memcpy(&value, bytes.data() + offset, sizeof value);
    return value; // the host is little-endian, as the AVR's ELF (checked in its header)
}

std::vector<char> readBounded(const std::filesystem::path& elf) {
    std::error_code error;
    const auto size = std::filesystem::file_size(elf, error);
    if (error || size > kMaxElfBytes) {
        throw AvrError(elf.string() + (error ? ": cannot read: " + error.message()
                                             : ": larger than 64 MiB: no firmware ELF"));
    }
    std::ifstream in(elf, std::ios::binary);
    std::vector<char> bytes(static_cast<std::size_t>(size));
    if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) {
        throw AvrError(elf.string() + ": cannot read");
    }
    return bytes;
}

} // namespace

std::optional<std::uint32_t> elfSymbol(const std::filesystem::path& elf, std::string_view name) {
    const std::vector<char> bytes = readBounded(elf);
    const auto header = at<Elf32_Ehdr>(bytes, 0, elf);
    if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 ||
        header.e_ident[EI_CLASS] != ELFCLASS32 || header.e_ident[EI_DATA] != ELFDATA2LSB ||
        header.e_shentsize != sizeof(Elf32_Shdr)) {
        throw AvrError(elf.string() + ": not an ELF32 little-endian file");
    }
    for (std::uint32_t i = 0; i < header.e_shnum; ++i) {
        const auto section =
            at<Elf32_Shdr>(bytes, header.e_shoff + std::uint64_t{i} * sizeof(Elf32_Shdr), elf);
        if (section.sh_type != SHT_SYMTAB || section.sh_entsize != sizeof(Elf32_Sym)) {
            continue;
        }
        const auto strings = at<Elf32_Shdr>(
            bytes, header.e_shoff + std::uint64_t{section.sh_link} * sizeof(Elf32_Shdr), elf);
        for (std::uint64_t s = 0; s < section.sh_size / sizeof(Elf32_Sym); ++s) {
            const auto symbol =
                at<Elf32_Sym>(bytes, section.sh_offset + s * sizeof(Elf32_Sym), elf);
            const std::uint64_t nameAt = std::uint64_t{strings.sh_offset} + symbol.st_name;
            if (symbol.st_name >= strings.sh_size || nameAt + name.size() >= bytes.size()) {
                continue;
            }
            if (std::memcmp(bytes.data() + nameAt, name.data(), name.size()) == 0 &&
                bytes[nameAt + name.size()] == '\0') {
                return symbol.st_value;
            }
        }
    }
    return std::nullopt;
}

} // namespace zmp::sim::avr
