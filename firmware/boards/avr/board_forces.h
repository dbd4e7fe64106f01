/* The 8 force sensors on ADC0..ADC7 (PF0..PF7, protocol order), 10-bit conversions against
 * AVCC, one after the other when the robot samples (8 x 104 us at the ADC's 125 kHz). */
#ifndef ZMP_AVR_FORCES_H
#define ZMP_AVR_FORCES_H

#include "zmp_wire.h"

#include <stdint.h>

void zmp_avr_forces_init(void);
void zmp_avr_forces_sample(uint16_t counts[ZMP_SENSOR_COUNT]);

#endif
