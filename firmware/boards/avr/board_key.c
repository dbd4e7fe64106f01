#include "board_key.h"

#include "zmp_avr_board.h"

#include <avr/eeprom.h>
#include <string.h>

static uint8_t key_[ZMP_MAC_KEY_SIZE];
/* seed (8 bytes), boot count (4, little-endian), draw counter (4, little-endian) */
static uint8_t input_[16];
static uint32_t draws_;

static void put32(uint8_t* at, uint32_t v) {
    at[0] = (uint8_t)v;
    at[1] = (uint8_t)(v >> 8);
    at[2] = (uint8_t)(v >> 16);
    at[3] = (uint8_t)(v >> 24);
}

uint8_t zmp_avr_key_load(uint8_t key[ZMP_MAC_KEY_SIZE]) {
    uint8_t magic[4];
    uint32_t boots;
    eeprom_read_block(magic, (const void*)ZMP_AVR_EEPROM_MAGIC_ADDR, sizeof magic);
    if (memcmp(magic, ZMP_AVR_EEPROM_MAGIC, sizeof magic) != 0) {
        return 0;
    }
    eeprom_read_block(key_, (const void*)ZMP_AVR_EEPROM_KEY_ADDR, sizeof key_);
    eeprom_read_block(input_, (const void*)ZMP_AVR_EEPROM_SEED_ADDR, 8);
    boots = eeprom_read_dword((const uint32_t*)ZMP_AVR_EEPROM_BOOTS_ADDR) + 1u;
    eeprom_update_dword((uint32_t*)ZMP_AVR_EEPROM_BOOTS_ADDR, boots);
    put32(input_ + 8, boots);
    memcpy(key, key_, sizeof key_);
    return 1;
}

void zmp_avr_key_random(uint8_t* bytes, size_t length) {
    while (length > 0) {
        uint64_t block;
        uint8_t i;
        put32(input_ + 12, draws_++);
        block = zmp_siphash24(key_, input_, sizeof input_);
        for (i = 0; i < 8u && length > 0; ++i, --length) {
            *bytes++ = (uint8_t)(block >> (8u * i));
        }
    }
}
