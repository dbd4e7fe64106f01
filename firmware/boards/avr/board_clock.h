/* The board's time: a millisecond clock (Timer0) and the 100 Hz tick of the control period
 * (Timer3), both from the 16 MHz crystal, never from the PC that may be simulating it. The tick's
 * interrupt starts that instant's force sample (board_forces.h); the main loop counts the ticks
 * by the samples it takes. */
#ifndef ZMP_AVR_CLOCK_H
#define ZMP_AVR_CLOCK_H

#include <stdint.h>

void zmp_avr_clock_init(void);
uint32_t zmp_avr_clock_ms(void);

#endif
