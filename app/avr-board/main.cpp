// zmp-avr-board: the robot's firmware on its AVR (ATmega2560, 16 MHz) in simavr, in the loop
// with the MuJoCo twin, served on a pseudo-terminal that the console opens as it would the
// board's serial port (docs/avr.md). Like zmp-robot-sim, the port's path is the first line of
// standard output ("pty PATH").
#include "AvrBoardOptions.h"
#include "CliOptions.h"
#include "StandardStreams.h"
#include "StopSignals.h"

#include "link/KeyFile.h"

#include "robot/DescriptionLoader.h"
#include "sim/PtyPort.h"
#include "sim/RobotCounters.h"
#include "sim/SimulatedRobot.h"
#include "sim/avr/AvrBoardRig.h"
#include "sim/avr/AvrMcu.h"
#include "sim/avr/EepromImage.h"
#include "sim/avr/FirmwareCounters.h"

#include "zmp_avr_board.h"

#include "core/Version.h"

#include <QCoreApplication>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace {

void printSummary(const zmp::sim::avr::RigStats& s) {
    const double periods = s.periods > 0 ? static_cast<double>(s.periods) : 1.0;
    std::fprintf(
        stderr,
        "zmp-avr-board: %.3f s of AVR time in %.3f s (x%.2f), %llu periods of %llu cycles; "
        "protocol work %.0f cycles per period on average, %llu in the busiest period (at %.2f s); "
        "%llu "
        "waits for the console, %llu stalls; %llu servo frames (%llu pulses refused); %llu "
        "bytes to the console, %llu from it\n",
        s.avrS, s.wallS, s.wallS > 0 ? s.avrS / s.wallS : 0.0,
        static_cast<unsigned long long>(s.periods),
        static_cast<unsigned long long>(s.cyclesPerPeriod), s.busyCycles / periods,
        static_cast<unsigned long long>(s.busiestPeriodCycles), s.busiestPeriodAtS,
        static_cast<unsigned long long>(s.answersAwaited),
        static_cast<unsigned long long>(s.stalls), static_cast<unsigned long long>(s.servoFrames),
        static_cast<unsigned long long>(s.pulsesRefused),
        static_cast<unsigned long long>(s.bytesToConsole),
        static_cast<unsigned long long>(s.bytesFromConsole));
}

/// The firmware's own counters, read from the AVR's RAM: what the board rejected, by reason.
void printCounters(const zmp::sim::avr::FirmwareCounterReader& reader,
                   const zmp::sim::avr::AvrMcu& mcu) {
    const auto c = reader.read(mcu);
    if (!c) {
        std::fprintf(
            stderr, "zmp-avr-board: the firmware publishes no counters (no " ZMP_AVR_COUNTERS_SYMBOL
                    " in its ELF)\n");
        return;
    }
    std::fprintf(stderr,
                 "zmp-avr-board: the firmware counted: %s; %lu sensor frames, %lu commands "
                 "applied, %lu ignored, %lu targets clamped, %lu errors sent (%lu beyond the "
                 "budget)\n",
                 zmp::sim::describeFromConsole(c->decoder, c->auth).c_str(),
                 static_cast<unsigned long>(c->robot.sensor_frames),
                 static_cast<unsigned long>(c->robot.commands_applied),
                 static_cast<unsigned long>(c->robot.commands_ignored),
                 static_cast<unsigned long>(c->robot.targets_clamped),
                 static_cast<unsigned long>(c->robot.errors_sent),
                 static_cast<unsigned long>(c->robot.errors_suppressed));
}

int serve(const zmp::avrboard::AvrBoardOptions& o, const std::atomic<bool>& stop) {
    const auto eeprom = zmp::sim::avr::eepromImage(o.key);
    zmp::sim::avr::AvrMcu mcu(o.firmware, eeprom);
    const zmp::sim::avr::FirmwareCounterReader counters(o.firmware);
    zmp::sim::SimulatedRobot twin(zmp::robot::paperRobot(), o.twin);
    zmp::sim::PtyPort port(115200, o.link);
    std::printf("pty %s\n", port.address().c_str());
    if (!port.link().empty()) {
        std::printf("link %s\n", port.link().c_str());
    }
    std::fflush(stdout);
    std::fprintf(stderr, "zmp-avr-board: %s on a simulated atmega2560 at 16 MHz\n",
                 o.firmware.c_str());
    if (o.key) {
        std::fprintf(stderr,
                     "zmp-avr-board: link authenticated (key %s in the EEPROM): unkeyed consoles "
                     "are refused\n",
                     qPrintable(zmp::link::fingerprint(*o.key)));
    } else {
        std::fprintf(stderr, "zmp-avr-board: link unauthenticated (no --key; EEPROM erased)\n");
    }
    zmp::sim::avr::AvrBoardRig rig(mcu, twin, port, o.rig);
    try {
        rig.run(stop);
    } catch (const zmp::sim::avr::AvrError& e) {
        printSummary(rig.stats());
        printCounters(counters, mcu);
        std::fprintf(stderr, "zmp-avr-board: %s\n", e.what());
        return zmp::cli::Failure;
    }
    printSummary(rig.stats());
    printCounters(counters, mcu);
    return zmp::cli::Ok;
}

int fail(const std::exception& e, const char* what, int code) {
    std::fprintf(stderr, "zmp-avr-board: %s%s\n", what, e.what());
    return code;
}

int run(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    zmp::cli::useLocaleFreeNumbers();
    QCoreApplication::setApplicationName(QStringLiteral("zmp-avr-board"));
    QCoreApplication::setApplicationVersion(QString::fromUtf8(zmp::kVersion));
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.contains(QStringLiteral("--version"))) {
        std::printf("zmp-avr-board %s\n", zmp::kVersion);
        return zmp::cli::Ok;
    }
    try {
        const auto options = zmp::avrboard::parseAvrBoardOptions(
            arguments, QCoreApplication::applicationDirPath().toStdString());
        if (!options) {
            return zmp::cli::Ok; // --help
        }
        return serve(*options, zmp::cli::stopOnTerminationSignals());
    } catch (const zmp::cli::UsageError& e) {
        return fail(e, "", zmp::cli::BadInput);
    } catch (const zmp::cli::IoFailure& e) {
        return fail(e, "", zmp::cli::IoError);
    } catch (const zmp::sim::avr::AvrError& e) {
        return fail(e, "", zmp::cli::BadInput);
    } catch (const zmp::sim::PortError& e) {
        return fail(e, "", zmp::cli::IoError);
    } catch (const std::exception& e) {
        return fail(e, "internal error: ", zmp::cli::Failure);
    }
}

} // namespace

int main(int argc, char** argv) {
    zmp::cli::guardStandardStreams();
    return zmp::cli::finishStandardOutput("zmp-avr-board", run(argc, argv));
}
