#include "board_servos.h"

#include "zmp_avr_board.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#define TICKS_PER_US 2u /* Timer1 at F_CPU / 8 */
#define FRAME_TICKS ((uint16_t)(ZMP_AVR_SERVO_FRAME_US * TICKS_PER_US))
#define GAP ZMP_JOINT_COUNT /* the state after the last pulse, until the frame ends */

static int16_t lower[ZMP_JOINT_COUNT];
static int16_t upper[ZMP_JOINT_COUNT];
static volatile uint16_t pulse_ticks[ZMP_JOINT_COUNT];
static volatile uint8_t active; /* bit j: servo j has a target */
static uint8_t state = GAP;
static uint16_t frame_start;

/* Each compare ends the current pulse and starts the next one in one write, the ISR's first:
 * both edges come the same number of cycles after the compare, so the pulse's width is exact.
 * The compare times are added up from the previous ones, so the ISR's latency does not
 * accumulate either. */
static uint8_t next_pins; /* PA0..PA6 as the next compare sets them */

ISR(TIMER1_COMPA_vect) {
    PORTA = (uint8_t)((PORTA & 0x80u) | next_pins);
    state = (uint8_t)(state == GAP ? 0u : state + 1u);
    if (state == 0u) {
        frame_start = OCR1A;
    }
    if (state < GAP) {
        OCR1A = (uint16_t)(OCR1A + pulse_ticks[state]);
    } else {
        OCR1A = (uint16_t)(frame_start + FRAME_TICKS);
    }
    /* After this pulse, the next servo's (none after the last: the frame's gap follows). */
    {
        const uint8_t after = (uint8_t)(state == GAP ? 0u : state + 1u);
        next_pins = (after < GAP && (active & (1u << after))) ? (uint8_t)(1u << after) : 0u;
    }
}

void zmp_avr_servos_init(const int16_t min_target[ZMP_JOINT_COUNT],
                         const int16_t max_target[ZMP_JOINT_COUNT]) {
    uint8_t j;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        lower[j] = min_target[j];
        upper[j] = max_target[j];
        pulse_ticks[j] = (uint16_t)(ZMP_AVR_PULSE_MIN_US * TICKS_PER_US);
    }
    PORTA &= (uint8_t)~0x7Fu;
    DDRA |= 0x7Fu;
    TCCR1A = 0;
    TCCR1B = (uint8_t)(1u << CS11); /* normal mode, /8 */
    OCR1A = (uint16_t)(TCNT1 + 100u);
    TIMSK1 = (uint8_t)(1u << OCIE1A);
}

static uint16_t ticks_of(uint8_t j, int16_t target) {
    const int32_t span = (int32_t)upper[j] - lower[j];
    const int32_t width = (int32_t)(ZMP_AVR_PULSE_MAX_US - ZMP_AVR_PULSE_MIN_US) * TICKS_PER_US;
    if (span <= 0) {
        return (uint16_t)((ZMP_AVR_PULSE_MIN_US + ZMP_AVR_PULSE_MAX_US) / 2 * TICKS_PER_US);
    }
    return (uint16_t)(ZMP_AVR_PULSE_MIN_US * TICKS_PER_US +
                      (((int32_t)target - lower[j]) * width + span / 2) / span);
}

void zmp_avr_servos_set(const int16_t targets[ZMP_JOINT_COUNT]) {
    uint16_t ticks[ZMP_JOINT_COUNT];
    uint8_t j;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        ticks[j] = ticks_of(j, targets[j]);
    }
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
            pulse_ticks[j] = ticks[j];
        }
        active = (uint8_t)((1u << ZMP_JOINT_COUNT) - 1u);
    }
}
