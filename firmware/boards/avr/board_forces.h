/* The 8 force sensors on ADC0..ADC7 (PF0..PF7, protocol order), 10-bit conversions against
 * AVCC. Sampled on the period's timer: each 100 Hz tick (Timer3's interrupt) notes the clock and
 * starts the first conversion, the ADC's interrupt stores each result and starts the next (8 x
 * 104 us at the ADC's 125 kHz), so the sample's instant is the tick's whatever the main loop is
 * doing (docs/avr.md, "Cycle counts"), and no interrupt waits on a conversion. */
#ifndef ZMP_AVR_FORCES_H
#define ZMP_AVR_FORCES_H

#include "zmp_wire.h"

#include <stdint.h>

/* One tick's sample: the millisecond clock at the tick, the 8 channels' counts. */
typedef struct zmp_avr_sample {
    uint32_t at_ms;
    uint16_t counts[ZMP_SENSOR_COUNT];
} zmp_avr_sample;

void zmp_avr_forces_init(void);
/* From the period timer's interrupt: a sample of this instant (`now_ms`) begins. */
void zmp_avr_forces_start(uint32_t now_ms);
/* The ticks whose sample completed since the last call (saturating at 255); when there are any,
 * `latest` gets the last of them. */
uint8_t zmp_avr_forces_take(zmp_avr_sample* latest);
/* A completed sample is waiting to be taken. */
uint8_t zmp_avr_forces_ready(void);

#endif
