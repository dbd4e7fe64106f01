#include "sim/avr/AvrBoardRig.h"

#include "zmp_avr_board.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace zmp::sim::avr {

namespace {

double wallNow() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

} // namespace

AvrBoardRig::AvrBoardRig(AvrMcu& mcu, SimulatedRobot& robot, BytePort& port,
                         const RigConfig& config)
    : mcu_(mcu)
    , robot_(robot)
    , port_(port)
    , config_(config)
    , pulses_(robot.description(), mcu.frequencyHz(), robot.servoTargets()) {
    stats_.cyclesPerPeriod =
        static_cast<std::uint64_t>(mcu.frequencyHz()) * ZMP_AVR_TICK_US / 1000000u;
    mcu_.onTransmit([this](std::uint8_t byte) { toConsole_.push_back(byte); });
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        mcu_.onEdge(ZMP_AVR_SERVO_PORT, static_cast<int>(j),
                    [this, j](bool level, AvrMcu::Cycle cycle) {
                        if (const auto targets = pulses_.edge(j, level, cycle)) {
                            robot_.setTargets(*targets);
                            ++stats_.servoFrames;
                        }
                    });
    }
    mcu_.onEdge(ZMP_AVR_WAIT_PORT, ZMP_AVR_WAIT_PIN,
                [this](bool level, AvrMcu::Cycle) { onWaitPin(level); });
    mcu_.onEdge(ZMP_AVR_BUSY_PORT, ZMP_AVR_BUSY_PIN,
                [this](bool level, AvrMcu::Cycle cycle) { onBusyPin(level, cycle); });
    // The twin's physics step in the AVR's cycles: the two advance together.
    const auto stepCycles = static_cast<AvrMcu::Cycle>(
        std::llround(robot.timestepS() * static_cast<double>(mcu.frequencyHz())));
    mcu_.every(stepCycles, [this] { stepTwin(); });
    stepTwin(); // the sensors read the standing twin from the first cycle
}

void AvrBoardRig::stepTwin() {
    if (mcu_.cycle() > 0) {
        robot_.step();
    }
    const RobotReading reading = robot_.read();
    for (std::size_t i = 0; i < reading.forces.size(); ++i) {
        mcu_.setAdcCounts(static_cast<int>(i), reading.forces[i]);
    }
    mcu_.setInput(ZMP_AVR_TILT_PORT, ZMP_AVR_TILT_PIN, reading.fallen);
    mcu_.stop(); // one step a slice: the rig looks at the port between steps
}

void AvrBoardRig::onWaitPin(bool level) {
    waiting_ = level;
    // The firmware raises the pin only with nothing left in hand; a byte still on its way in
    // will lower it again.
    if (level && mcu_.receiveIdle()) {
        paused_ = true;
        ++stats_.answersAwaited;
        mcu_.stop();
    }
}

void AvrBoardRig::onBusyPin(bool level, AvrMcu::Cycle cycle) {
    if (level) {
        busySince_ = cycle;
        return;
    }
    const std::uint64_t busy = cycle - busySince_;
    const std::uint64_t period = busySince_ / stats_.cyclesPerPeriod;
    stats_.busyCycles += busy;
    if (period != busyPeriod_) {
        busyPeriod_ = period;
        busyInPeriod_ = 0;
    }
    busyInPeriod_ += busy;
    if (busyInPeriod_ > stats_.busiestPeriodCycles) {
        stats_.busiestPeriodCycles = busyInPeriod_;
        stats_.busiestPeriodAtS =
            static_cast<double>(period * stats_.cyclesPerPeriod) / mcu_.frequencyHz();
    }
}

void AvrBoardRig::flush() {
    if (!toConsole_.empty()) {
        stats_.bytesToConsole += toConsole_.size();
        port_.write(toConsole_);
        toConsole_.clear();
    }
}

void AvrBoardRig::run(const std::atomic<bool>& stop) {
    const double startWall = wallNow();
    const BytePort::OnBytes onBytes = [this](std::span<const std::uint8_t> bytes) {
        stats_.bytesFromConsole += bytes.size();
        mcu_.receive(bytes);
        paused_ = false; // the console spoke: the AVR's time goes on
    };
    // Real-time pacing: the AVR's time may not run ahead of the wall clock since the anchor.
    double anchorWall = startWall;
    double anchorAvr = mcu_.timeS();
    bool realTime = true;
    bool stalled = false;
    double pausedSince = -1;
    while (!stop.load(std::memory_order_relaxed)) {
        if (config_.durationS > 0 && mcu_.timeS() >= config_.durationS) {
            break;
        }
        const double now = wallNow();
        if (paused_) {
            if (pausedSince < 0) {
                pausedSince = now;
            }
            if (now - pausedSince < config_.stallTimeoutS) {
                port_.wait(pausedSince + config_.stallTimeoutS - now, onBytes);
                continue;
            }
            paused_ = false; // the console is silent: the robot's own time goes on
            stalled = true;
            ++stats_.stalls;
        }
        pausedSince = -1;
        if (stalled && !waiting_) {
            stalled = false; // answered again: back in lock-step
        }
        lockStep_ = lockStep_ || stats_.answersAwaited > 0;
        const bool pace = !lockStep_ || stalled;
        if (pace && !realTime) {
            anchorWall = now;
            anchorAvr = mcu_.timeS();
        }
        realTime = pace;
        if (pace) {
            const double ahead = (mcu_.timeS() - anchorAvr) - (now - anchorWall);
            if (ahead > 0) {
                port_.wait(ahead, onBytes);
                continue;
            }
        }
        port_.wait(0, onBytes);
        if (paused_) {
            continue;
        }
        mcu_.runUntil(std::numeric_limits<AvrMcu::Cycle>::max());
        flush();
    }
    flush();
    stats_.periods = mcu_.cycle() / stats_.cyclesPerPeriod;
    stats_.pulsesRefused = pulses_.refused();
    stats_.avrS = mcu_.timeS();
    stats_.wallS = wallNow() - startWall;
}

} // namespace zmp::sim::avr
