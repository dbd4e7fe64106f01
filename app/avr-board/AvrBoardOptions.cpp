#include "AvrBoardOptions.h"

#include "CliOptions.h"
#include "KeyOption.h"

#include <limits>
#include <system_error>

namespace zmp::avrboard {

namespace {

constexpr const char* kFirmwareName = "zmp-avr-firmware.elf";

/// --firmware, or the ELF beside the program (the build tree), or where it is installed.
std::filesystem::path firmware(const cli::CliParser& p, const std::filesystem::path& programDir) {
    if (p.isSet(QStringLiteral("firmware"))) {
        const std::filesystem::path given = p.value(QStringLiteral("firmware")).toStdString();
        std::error_code error;
        if (!std::filesystem::is_regular_file(given, error)) {
            throw cli::IoFailure("--firmware " + given.string() + ": no such file");
        }
        return given;
    }
    const std::filesystem::path candidates[] = {
        programDir / kFirmwareName, programDir / "../share/zmp-console/avr" / kFirmwareName};
    for (const auto& candidate : candidates) {
        std::error_code error;
        if (std::filesystem::is_regular_file(candidate, error)) {
            return candidate;
        }
    }
    throw cli::IoFailure("no firmware beside the program or in ../share/zmp-console/avr (" +
                         std::string(kFirmwareName) + "): give --firmware FILE");
}

} // namespace

std::optional<AvrBoardOptions> parseAvrBoardOptions(const QStringList& arguments,
                                                    const std::filesystem::path& programDir) {
    auto p = cli::CliParser::forProgram(
        QStringLiteral("zmp-avr-board"),
        QStringLiteral("The robot's firmware on its AVR in simavr, with the MuJoCo twin as the "
                       "robot, on a pseudo-terminal the console opens like the board's serial "
                       "port."));
    p.addOption({QStringLiteral("firmware"),
                 QStringLiteral("The firmware's ELF (default: zmp-avr-firmware.elf beside the "
                                "program, or in ../share/zmp-console/avr)."),
                 QStringLiteral("FILE")});
    p.addOption(cli::keyOption());
    p.addOption({QStringLiteral("link"),
                 QStringLiteral("Make a symlink of this name to the "
                                "pseudo-terminal."),
                 QStringLiteral("PATH")});
    p.addOption({QStringLiteral("stall-ms"),
                 QStringLiteral("Silence from the console after which the AVR runs on in real "
                                "time (default 250)."),
                 QStringLiteral("MS")});
    p.addOption({QStringLiteral("duration"), QStringLiteral("Stop after this much AVR time."),
                 QStringLiteral("S")});
    p.addOption({QStringLiteral("seed"),
                 QStringLiteral("Seed of the twin's sensor noise (default 1)."),
                 QStringLiteral("N")});
    if (!p.parse(arguments)) {
        return std::nullopt;
    }
    AvrBoardOptions o;
    o.firmware = firmware(p, programDir);
    // The key is programmed into the EEPROM image: the firmware itself is the same for every
    // robot (docs/avr.md, "Key").
    o.key = cli::keyFromOption(p);
    o.link = p.value(QStringLiteral("link")).toStdString();
    o.rig.stallTimeoutS = p.number(QStringLiteral("stall-ms"), 250, 1, 60000) / 1e3;
    o.rig.durationS = p.number(QStringLiteral("duration"), 0, 0, 1e7);
    o.twin.seed = static_cast<std::uint64_t>(
        p.integer(QStringLiteral("seed"), 1, 0, std::numeric_limits<long long>::max()));
    return o;
}

} // namespace zmp::avrboard
