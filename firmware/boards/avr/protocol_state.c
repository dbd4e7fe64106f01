/* The robot's state as a board keeps it (one zmp_robot), so that the ATmega328P's measure of
 * the protocol side (CMakeLists.txt, docs/avr.md) counts the RAM it needs as well as its
 * code. */
#include "zmp_robot.h"

zmp_robot zmp_avr_protocol_state;
