/*
 * The AVR board's facts that the firmware and the PC harness (zmp-avr-board, sim/avr) must agree
 * on, in one place (docs/avr.md): the MCU and its clock, which pin does what, the servo pulse's
 * mapping to a joint's range, the ADC's reference and the EEPROM's layout. Plain C, no AVR
 * header: the harness includes it too.
 */
#ifndef ZMP_AVR_BOARD_H
#define ZMP_AVR_BOARD_H

#define ZMP_AVR_MCU "atmega2560"
#define ZMP_AVR_F_CPU 16000000UL

/* UART0 at 115200 baud: U2X0 with UBRR0 = 16 gives 117647 baud (+2.1 %, within 8N1's margin). */
#define ZMP_AVR_BAUD 115200UL
#define ZMP_AVR_UBRR 16

/* The period's timer (Timer3, CTC, /8: 2 MHz) ticks at 100 Hz; a period is a whole number of
 * ticks (the robot's period_step_us). */
#define ZMP_AVR_TICK_US 10000UL

/* The force sensors: ADC0..ADC7 (PF0..PF7) in protocol order, AVCC (5 V) as the reference. */
#define ZMP_AVR_ADC_REFERENCE_MV 5000

/* The servos: 7 pulses on PA0..PA6 in protocol order (enum zmp_joint), one after the other in
 * each 20 ms frame (50 Hz). A pulse of ZMP_AVR_PULSE_MIN_US is the joint's lower limit,
 * ZMP_AVR_PULSE_MAX_US its upper limit, linear in between (each servo's horn is set so). */
#define ZMP_AVR_SERVO_PORT 'A'
#define ZMP_AVR_SERVO_FRAME_US 20000UL
#define ZMP_AVR_PULSE_MIN_US 1000
#define ZMP_AVR_PULSE_MAX_US 2000

/* PB7 (the Mega's LED): high while the robot waits for the console's answer to its last SENSOR
 * frame, that frame wholly handed to the UART and every byte received dealt with; the receive
 * interrupt lowers it (lock-step, docs/avr.md). */
#define ZMP_AVR_WAIT_PORT 'B'
#define ZMP_AVR_WAIT_PIN 7
/* PB6: high while the firmware works on the protocol (a period, or received bytes), for cycle
 * counts measured on a logic analyser or in simavr. */
#define ZMP_AVR_BUSY_PORT 'B'
#define ZMP_AVR_BUSY_PIN 6
/* PC0: the torso's tilt switch, high when the robot lies down (ZMP_STATUS_FALLEN). */
#define ZMP_AVR_TILT_PORT 'C'
#define ZMP_AVR_TILT_PIN 0

/* EEPROM: the link's key and the nonce generator's seed (docs/avr.md, "Key"). An EEPROM
 * without the magic (erased: 0xFF) is a board without a key. */
#define ZMP_AVR_EEPROM_MAGIC_ADDR 0  /* 4 bytes, "ZMPK" */
#define ZMP_AVR_EEPROM_KEY_ADDR 4    /* 16 bytes */
#define ZMP_AVR_EEPROM_SEED_ADDR 20  /* 8 bytes, written once when the key is */
#define ZMP_AVR_EEPROM_BOOTS_ADDR 28 /* 4 bytes, little-endian, counted up at every boot */
#define ZMP_AVR_EEPROM_SIZE 32
#define ZMP_AVR_EEPROM_MAGIC "ZMPK"

/* The firmware's counters, for whoever reads the AVR's RAM (a debugger, zmp-avr-board at its
 * end): the object of this name holds three 16-bit little-endian RAM addresses, of the robot's
 * zmp_auth_stats (frames rejected by reason), zmp_decoder_stats and zmp_robot_stats, each of
 * 32-bit little-endian counters in their headers' order. */
#define ZMP_AVR_COUNTERS_SYMBOL "zmp_avr_counters"
#define ZMP_AVR_COUNTERS_ADDRESSES 3

/* The robot id in the board's HELLO: "ZMPA". */
#define ZMP_AVR_ROBOT_ID 0x5A4D5041UL

#endif /* ZMP_AVR_BOARD_H */
