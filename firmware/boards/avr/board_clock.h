/* The board's time: a millisecond clock (Timer0) and the 100 Hz tick of the control period
 * (Timer3), both from the 16 MHz crystal, never from the PC that may be simulating it. */
#ifndef ZMP_AVR_CLOCK_H
#define ZMP_AVR_CLOCK_H

#include <stdint.h>

void zmp_avr_clock_init(void);
uint32_t zmp_avr_clock_ms(void);
/* Period ticks (ZMP_AVR_TICK_US each) since the last call. */
uint8_t zmp_avr_clock_take_ticks(void);
/* A tick is waiting to be taken. */
uint8_t zmp_avr_clock_ticked(void);

#endif
