/* The 7 servo outputs (PA0..PA6, protocol order): 50 Hz frames of 1-2 ms pulses, one servo
 * after the other, timed by Timer1's compare interrupt at 0.5 us resolution. A joint's lower
 * limit is a 1 ms pulse, its upper limit 2 ms (zmp_avr_board.h). A servo gets no pulse (it is
 * limp) until its first target. */
#ifndef ZMP_AVR_SERVOS_H
#define ZMP_AVR_SERVOS_H

#include "zmp_wire.h"

#include <stdint.h>

void zmp_avr_servos_init(const int16_t min_target[ZMP_JOINT_COUNT],
                         const int16_t max_target[ZMP_JOINT_COUNT]);
/* Targets in 1e-4 rad, within the limits given to init (zmp_robot clamps them). */
void zmp_avr_servos_set(const int16_t targets[ZMP_JOINT_COUNT]);

#endif
