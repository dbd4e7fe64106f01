#pragma once
// The board's microcontroller in simavr (docs/avr.md): the firmware's ELF on the ATmega of
// firmware/boards/avr/zmp_avr_board.h, its EEPROM image, and its pins as the harness sees them:
// the UART's bytes both ways, pin edges with the cycle they happened at, input pins, the ADC's
// voltages and cycle timers. Time is the AVR's own (its cycle count): nothing here looks at
// the PC's clock, and the CPU's sleep is not turned into a real wait. One thread.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

struct avr_t;
struct avr_symbol_t;

namespace zmp::sim::avr {

/// The ELF could not be loaded, or the AVR stopped (it crashed, or slept with interrupts off).
class AvrError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class AvrMcu {
public:
    using Cycle = std::uint64_t;
    using OnByte = std::function<void(std::uint8_t)>;
    using OnEdge = std::function<void(bool level, Cycle cycle)>;
    using OnTimer = std::function<void()>;

    /// Loads `elf` onto the board's MCU with `eeprom` (its image, from address 0). Throws
    /// AvrError.
    AvrMcu(const std::filesystem::path& elf, std::span<const std::uint8_t> eeprom);
    ~AvrMcu();
    AvrMcu(const AvrMcu&) = delete;
    AvrMcu& operator=(const AvrMcu&) = delete;

    Cycle cycle() const;
    double timeS() const;
    std::uint32_t frequencyHz() const;

    /// Runs until `cycle` is reached or stop() is called from a callback. Throws AvrError.
    void runUntil(Cycle cycle);
    /// From a callback: runUntil returns after the current instruction.
    void stop() { stopRequested_ = true; }

    // ---- the UART (USART0), at the line's byte rate ----
    void onTransmit(OnByte onByte) { onTransmit_ = std::move(onByte); }
    /// Bytes towards the AVR: handed to its receiver one byte time apart, never more than its
    /// receive buffer holds (simavr's XON/XOFF), so none is lost to an overrun.
    void receive(std::span<const std::uint8_t> bytes);
    /// Every byte given to receive() has been read from the UART by the firmware.
    bool receiveIdle() const { return rxQueue_.empty() && !inFifo_; }
    Cycle cyclesPerByte() const { return cyclesPerByte_; }

    // ---- pins ----
    /// Each change of an output pin (`port` 'A'..'L', `pin` 0..7).
    void onEdge(char port, int pin, OnEdge onEdge);
    /// Drives an input pin.
    void setInput(char port, int pin, bool level);
    /// The voltage at ADC `channel` such that the AVR's conversion reads `counts` (0..1023)
    /// against its AVCC reference.
    void setAdcCounts(int channel, std::uint16_t counts);

    /// `length` bytes of the AVR's data space from `address` (its RAM as the CPU addresses
    /// it). Throws AvrError beyond the RAM's end.
    std::vector<std::uint8_t> readData(std::uint32_t address, std::size_t length) const;

    /// Calls `onTimer` every `periodCycles`, the first time `periodCycles` from now.
    void every(Cycle periodCycles, OnTimer onTimer);

private:
    struct Edge {
        AvrMcu* self;
        OnEdge callback;
    };
    struct Timer {
        AvrMcu* self;
        Cycle period;
        OnTimer callback;
    };
    static std::uint64_t feedByte(avr_t* avr, std::uint64_t when, void* param);

    avr_t* avr_ = nullptr;
    avr_symbol_t** symbols_ = nullptr; ///< the ELF's symbols, simavr's malloc'd copies
    std::uint32_t symbolCount_ = 0;
    bool stopRequested_ = false;
    OnByte onTransmit_;
    std::deque<std::uint8_t> rxQueue_;
    bool rxFull_ = false;  ///< the AVR's receive buffer said XOFF
    bool inFifo_ = false;  ///< bytes are in the UART's receive buffer (until its XON)
    bool feeding_ = false; ///< the byte feeder's timer runs
    Cycle cyclesPerByte_ = 0;
    std::vector<std::unique_ptr<Edge>> edges_;
    std::vector<std::unique_ptr<Timer>> timers_;
};

} // namespace zmp::sim::avr
