#pragma once
// zmp-avr-board's run loop (docs/avr.md): the firmware's AVR in simavr wired to the MuJoCo
// twin and to a port the console opens. The force sensors' ADC counts come from the twin's
// sensor model, the servo pulses the AVR makes become the twin's servo targets, the torso's
// tilt switch reads the twin's fall, and the twin takes one physics step per physics step of
// the AVR's own time (a cycle timer): the two share one clock, the AVR's crystal.
//
// Pacing, like zmp-robot-sim's fast mode (sim/SimServer.h): the AVR's wait pin rises when its
// SENSOR frame is all sent, unanswered, and it has nothing else in hand; the rig then stops the
// AVR's time until the console's bytes arrive, so the console's latency is not the robot's (the
// robot's 500 ms watchdog counts AVR time). A console silent for the stall timeout (wall time)
// lets the AVR run on in real time, so that its watchdog sees the silence. Before any console,
// and when stalled, the AVR runs no faster than real time.

#include "sim/BytePort.h"
#include "sim/SimulatedRobot.h"
#include "sim/avr/AvrMcu.h"
#include "sim/avr/ServoPulses.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace zmp::sim::avr {

struct RigConfig {
    /// Wall time the AVR waits for an answer before it runs on in real time.
    double stallTimeoutS = 0.25;
    /// Stop after this much AVR time (0: run until stopped).
    double durationS = 0;
};

struct RigStats {
    std::uint64_t periods = 0;        ///< the AVR's 100 Hz ticks passed
    std::uint64_t stalls = 0;         ///< waits for the console that ran into the stall timeout
    std::uint64_t answersAwaited = 0; ///< times the AVR's time stopped for the console
    std::uint64_t bytesToConsole = 0;
    std::uint64_t bytesFromConsole = 0;
    std::uint64_t servoFrames = 0; ///< complete 50 Hz pulse frames, applied to the twin
    std::uint64_t pulsesRefused = 0;
    /// Cycles with the busy pin high (the firmware at work on the protocol: received bytes, a
    /// period's SENSOR frame; the sampling is the interrupts'), in all and in the busiest
    /// period.
    std::uint64_t busyCycles = 0;
    std::uint64_t busiestPeriodCycles = 0;
    double busiestPeriodAtS = 0; ///< the AVR's time at that period's start
    std::uint64_t cyclesPerPeriod = 0;
    double avrS = 0;
    double wallS = 0;
};

class AvrBoardRig {
public:
    /// `mcu`, `robot` and `port` must outlive the rig.
    AvrBoardRig(AvrMcu& mcu, SimulatedRobot& robot, BytePort& port, const RigConfig& config);
    AvrBoardRig(const AvrBoardRig&) = delete;
    AvrBoardRig& operator=(const AvrBoardRig&) = delete;

    /// Runs until `stop` turns true or the duration is reached. Throws AvrError.
    void run(const std::atomic<bool>& stop);
    const RigStats& stats() const { return stats_; }

private:
    void stepTwin();
    void onWaitPin(bool level);
    void onBusyPin(bool level, AvrMcu::Cycle cycle);
    void flush();

    AvrMcu& mcu_;
    SimulatedRobot& robot_;
    BytePort& port_;
    RigConfig config_;
    RigStats stats_;
    ServoPulses pulses_;
    std::vector<std::uint8_t> toConsole_;
    bool waiting_ = false;    ///< the wait pin is high
    bool paused_ = false;     ///< the AVR's time stands until the console's bytes come
    bool lockStep_ = false;   ///< the AVR has waited for a console once
    bool rxInFlight_ = false; ///< a byte was handed to the UART and not read yet
    AvrMcu::Cycle busySince_ = 0;
    std::uint64_t busyPeriod_ = 0;
    std::uint64_t busyInPeriod_ = 0;
};

} // namespace zmp::sim::avr
