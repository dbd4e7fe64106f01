#include "sim/avr/AvrMcu.h"

#include "zmp_avr_board.h"

#include <cstdlib>
#include <simavr/avr_adc.h>
#include <simavr/avr_eeprom.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_io.h>
#include <simavr/sim_irq.h>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace zmp::sim::avr {

namespace {

avr_irq_t* uartIrq(avr_t* avr, int which) {
    return avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), which);
}

avr_irq_t* pinIrq(avr_t* avr, char port, int pin) {
    avr_irq_t* irq = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(port), pin);
    if (irq == nullptr) {
        throw AvrError(std::string("the MCU has no pin P") + port + std::to_string(pin));
    }
    return irq;
}

// simavr's messages: its warnings and errors on standard error (standard output is the
// program's own, "pty PATH" first); its notes on what it loaded and traces are left out.
void logToStandardError(avr_t*, const int level, const char* format, va_list arguments) {
    if (level <= LOG_WARNING) {
        std::fputs("zmp-avr-board: simavr: ", stderr);
        std::vfprintf(stderr, format, arguments);
    }
}

// The CPU's sleep: simavr would wait in real time for the cycles skipped; the harness keeps its
// own pace (sim/avr/AvrBoardRig), so the skip costs nothing here.
void noRealTimeSleep(avr_t*, avr_cycle_count_t) {}

} // namespace

AvrMcu::AvrMcu(const std::filesystem::path& elf, std::span<const std::uint8_t> eeprom) {
    avr_global_logger_set(&logToStandardError);
    elf_firmware_t firmware{};
    if (elf_read_firmware(elf.c_str(), &firmware) != 0) {
        throw AvrError("cannot load the firmware " + elf.string() + " (not an AVR ELF file?)");
    }
    avr_ = avr_make_mcu_by_name(ZMP_AVR_MCU);
    if (avr_ == nullptr) {
        throw AvrError("simavr has no " ZMP_AVR_MCU);
    }
    avr_init(avr_);
    avr_load_firmware(avr_, &firmware);
    // simavr copied the flash image into the MCU; the image and its symbol table are the
    // caller's to free (the symbols once the MCU is gone: a tracing build points at them).
    std::free(firmware.flash);
    firmware.flash = nullptr;
    symbols_ = firmware.symbol;
    symbolCount_ = firmware.symbolcount;
    avr_->frequency = ZMP_AVR_F_CPU;
    avr_->vcc = avr_->avcc = avr_->aref = ZMP_AVR_ADC_REFERENCE_MV;
    avr_->sleep = &noRealTimeSleep;
    if (!eeprom.empty()) {
        avr_eeprom_desc_t image{const_cast<std::uint8_t*>(eeprom.data()), 0,
                                static_cast<std::uint32_t>(eeprom.size())};
        // simavr 1.6 answers -1 when it took the image, -2 when it did not.
        if (avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &image) == -2) {
            throw AvrError("the EEPROM image does not fit the " ZMP_AVR_MCU "'s EEPROM");
        }
    }
    // The UART's bytes are the link's, not text for simavr's console, and polling its status
    // must not make simavr wait in real time.
    std::uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    // 8N1: ten bit times per byte at the baud rate UBRR gives with U2X (zmp_avr_board.h).
    cyclesPerByte_ = 10ull * 8ull * (ZMP_AVR_UBRR + 1ull);

    avr_irq_register_notify(
        uartIrq(avr_, UART_IRQ_OUTPUT),
        [](avr_irq_t*, std::uint32_t value, void* param) {
            auto* self = static_cast<AvrMcu*>(param);
            if (self->onTransmit_) {
                self->onTransmit_(static_cast<std::uint8_t>(value));
            }
        },
        this);
    avr_irq_register_notify(
        uartIrq(avr_, UART_IRQ_OUT_XOFF),
        [](avr_irq_t*, std::uint32_t value, void* param) {
            static_cast<AvrMcu*>(param)->rxFull_ = value != 0;
        },
        this);
    avr_irq_register_notify(
        uartIrq(avr_, UART_IRQ_OUT_XON),
        [](avr_irq_t*, std::uint32_t value, void* param) {
            if (value != 0) { // the receive buffer is empty: the firmware read it all
                static_cast<AvrMcu*>(param)->rxFull_ = false;
                static_cast<AvrMcu*>(param)->inFifo_ = false;
            }
        },
        this);
}

AvrMcu::~AvrMcu() {
    if (avr_ != nullptr) {
        avr_terminate(avr_);
    }
    for (std::uint32_t i = 0; i < symbolCount_; ++i) {
        std::free(symbols_[i]);
    }
    std::free(symbols_);
}

AvrMcu::Cycle AvrMcu::cycle() const {
    return avr_->cycle;
}

double AvrMcu::timeS() const {
    return static_cast<double>(avr_->cycle) / avr_->frequency;
}

std::uint32_t AvrMcu::frequencyHz() const {
    return avr_->frequency;
}

void AvrMcu::runUntil(Cycle until) {
    stopRequested_ = false;
    while (avr_->cycle < until && !stopRequested_) {
        const int state = avr_run(avr_);
        if (state == cpu_Done || state == cpu_Crashed) {
            throw AvrError(state == cpu_Crashed
                               ? "the AVR crashed"
                               : "the AVR stopped (it slept with interrupts off, or exited)");
        }
    }
}

std::uint64_t AvrMcu::feedByte(avr_t*, std::uint64_t when, void* param) {
    auto* self = static_cast<AvrMcu*>(param);
    if (self->rxQueue_.empty()) {
        self->feeding_ = false;
        return 0;
    }
    if (!self->rxFull_) {
        const std::uint8_t byte = self->rxQueue_.front();
        self->rxQueue_.pop_front();
        self->inFifo_ = true;
        avr_raise_irq(uartIrq(self->avr_, UART_IRQ_INPUT), byte);
    }
    return when + self->cyclesPerByte_;
}

void AvrMcu::receive(std::span<const std::uint8_t> bytes) {
    rxQueue_.insert(rxQueue_.end(), bytes.begin(), bytes.end());
    if (!feeding_ && !rxQueue_.empty()) {
        feeding_ = true;
        avr_cycle_timer_register(avr_, cyclesPerByte_, &AvrMcu::feedByte, this);
    }
}

void AvrMcu::onEdge(char port, int pin, OnEdge onEdge) {
    edges_.push_back(std::make_unique<Edge>(Edge{this, std::move(onEdge)}));
    avr_irq_register_notify(
        pinIrq(avr_, port, pin),
        [](avr_irq_t*, std::uint32_t value, void* param) {
            auto* edge = static_cast<Edge*>(param);
            edge->callback(value != 0, edge->self->avr_->cycle);
        },
        edges_.back().get());
}

void AvrMcu::setInput(char port, int pin, bool level) {
    avr_raise_irq(pinIrq(avr_, port, pin), level ? 1 : 0);
}

void AvrMcu::setAdcCounts(int channel, std::uint16_t counts) {
    // simavr converts millivolts as mV * 1023 / Vref, rounded down (the datasheet's 1024 is
    // not simavr's): the smallest voltage of the code's step gives exactly `counts`.
    const std::uint32_t vref = avr_->avcc;
    const std::uint32_t millivolts = (static_cast<std::uint32_t>(counts) * vref + 1022u) / 1023u;
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + channel), millivolts);
}

std::vector<std::uint8_t> AvrMcu::readData(std::uint32_t address, std::size_t length) const {
    const std::uint64_t end = std::uint64_t{address} + length;
    if (end > std::uint64_t{avr_->ramend} + 1u) {
        throw AvrError("the data address " + std::to_string(address) + " (+" +
                       std::to_string(length) + ") is beyond the AVR's RAM");
    }
    return {avr_->data + address, avr_->data + end};
}

void AvrMcu::every(Cycle periodCycles, OnTimer onTimer) {
    timers_.push_back(std::make_unique<Timer>(Timer{this, periodCycles, std::move(onTimer)}));
    avr_cycle_timer_register(
        avr_, periodCycles,
        [](avr_t*, avr_cycle_count_t when, void* param) -> avr_cycle_count_t {
            auto* timer = static_cast<Timer*>(param);
            timer->callback();
            return when + timer->period;
        },
        timers_.back().get());
}

} // namespace zmp::sim::avr
