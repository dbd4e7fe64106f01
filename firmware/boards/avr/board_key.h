/* The link's key and the session nonces (docs/avr.md, "Key"). The key lives in the EEPROM
 * (zmp_avr_board.h's layout), written when the board is programmed (avrdude -U eeprom:w:...,
 * or zmp-avr-board --key FILE), so one firmware image serves every robot. The AVR has no
 * random source: a nonce is SipHash-2-4 under the key of (the seed programmed with the key,
 * the boot count kept in the EEPROM, a counter of this boot), unpredictable without the key
 * and never repeated while the boot count is not. */
#ifndef ZMP_AVR_KEY_H
#define ZMP_AVR_KEY_H

#include "zmp_mac.h"

#include <stddef.h>
#include <stdint.h>

/* Reads the EEPROM; returns 1 and the key when the board has one, 0 when not. Counts the
 * boot. */
uint8_t zmp_avr_key_load(uint8_t key[ZMP_MAC_KEY_SIZE]);
/* `length` nonce bytes (zmp_board.random); only after zmp_avr_key_load returned 1. */
void zmp_avr_key_random(uint8_t* bytes, size_t length);

#endif
