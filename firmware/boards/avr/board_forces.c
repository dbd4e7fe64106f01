#include "board_forces.h"

#include <avr/io.h>

void zmp_avr_forces_init(void) {
    DIDR0 = 0xFFu; /* PF0..PF7 are analog only: no digital input buffer */
    ADCSRB = 0;    /* MUX5 = 0: channels 0..7 */
    /* Enabled, /128: 125 kHz at 16 MHz, within the 50-200 kHz of full resolution. */
    ADCSRA = (uint8_t)((1u << ADEN) | (1u << ADPS2) | (1u << ADPS1) | (1u << ADPS0));
}

void zmp_avr_forces_sample(uint16_t counts[ZMP_SENSOR_COUNT]) {
    uint8_t channel;
    for (channel = 0; channel < ZMP_SENSOR_COUNT; ++channel) {
        ADMUX = (uint8_t)((1u << REFS0) | channel); /* AVCC reference, right-adjusted */
        ADCSRA |= (uint8_t)(1u << ADSC);
        while (ADCSRA & (1u << ADSC)) {
        }
        counts[channel] = ADC; /* ADCL first, then ADCH */
    }
}
