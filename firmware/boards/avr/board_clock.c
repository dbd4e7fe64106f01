#include "board_clock.h"

#include "board_forces.h"

#include "zmp_avr_board.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

static volatile uint32_t ms;

ISR(TIMER0_COMPA_vect) {
    ++ms;
}

/* Timer0 runs a few cycles ahead of Timer3 (started first, same prescaler, 16,000 against
 * 160,000 cycles) and its vector comes first when both are pending: the tick reads the
 * millisecond it falls on, every tick 10 ms after the last. */
ISR(TIMER3_COMPA_vect) {
    zmp_avr_forces_start(ms); /* an ISR: ms does not change under it */
}

void zmp_avr_clock_init(void) {
    /* Timer0: CTC, /64 (250 kHz), 250 counts: 1 kHz. */
    TCCR0A = (uint8_t)(1u << WGM01);
    TCCR0B = (uint8_t)((1u << CS01) | (1u << CS00));
    OCR0A = (uint8_t)(ZMP_AVR_F_CPU / 64u / 1000u - 1u);
    TIMSK0 = (uint8_t)(1u << OCIE0A);
    /* Timer3: CTC, /8 (2 MHz), one tick every ZMP_AVR_TICK_US. */
    TCCR3A = 0;
    TCCR3B = (uint8_t)((1u << WGM32) | (1u << CS31));
    OCR3A = (uint16_t)(ZMP_AVR_F_CPU / 8u / 1000000u * ZMP_AVR_TICK_US - 1u);
    TIMSK3 = (uint8_t)(1u << OCIE3A);
}

uint32_t zmp_avr_clock_ms(void) {
    uint32_t now;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        now = ms;
    }
    return now;
}
