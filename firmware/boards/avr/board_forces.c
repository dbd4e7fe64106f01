#include "board_forces.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <string.h>
#include <util/atomic.h>

static zmp_avr_sample converting;                   /* the ADC interrupt's */
static volatile uint8_t channel = ZMP_SENSOR_COUNT; /* the one converting; 8: the ADC is idle */
static zmp_avr_sample done;                         /* the last completed sample */
static volatile uint8_t completed;                  /* samples completed, not yet taken */

static void convert(uint8_t c) {
    ADMUX = (uint8_t)((1u << REFS0) | c); /* AVCC reference, right-adjusted */
    ADCSRA |= (uint8_t)(1u << ADSC);
}

void zmp_avr_forces_init(void) {
    DIDR0 = 0xFFu; /* PF0..PF7 are analog only: no digital input buffer */
    ADCSRB = 0;    /* MUX5 = 0: channels 0..7 */
    /* Enabled, its interrupt on, /128: 125 kHz at 16 MHz, within the 50-200 kHz of full
     * resolution. */
    ADCSRA = (uint8_t)((1u << ADEN) | (1u << ADIE) | (1u << ADPS2) | (1u << ADPS1) | (1u << ADPS0));
}

void zmp_avr_forces_start(uint32_t now_ms) {
    if (channel != ZMP_SENSOR_COUNT) {
        return; /* the last tick's still converting (8 x 104 us against 10 ms: never) */
    }
    converting.at_ms = now_ms;
    channel = 0;
    convert(0);
}

ISR(ADC_vect) {
    converting.counts[channel] = ADC; /* ADCL first, then ADCH */
    if (++channel < ZMP_SENSOR_COUNT) {
        convert(channel);
        return;
    }
    memcpy(&done, &converting, sizeof done);
    if (completed != 0xFFu) {
        ++completed;
    }
}

uint8_t zmp_avr_forces_take(zmp_avr_sample* latest) {
    uint8_t n;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        n = completed;
        completed = 0;
        if (n != 0) {
            memcpy(latest, &done, sizeof *latest);
        }
    }
    return n;
}

uint8_t zmp_avr_forces_ready(void) {
    return completed != 0u;
}
