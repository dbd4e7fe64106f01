#include "sim/avr/EepromImage.h"

#include "zmp_avr_board.h"

#include <algorithm>
#include <cstring>

namespace zmp::sim::avr {

std::vector<std::uint8_t> eepromImage(const std::optional<link::LinkKey>& key) {
    std::vector<std::uint8_t> image(ZMP_AVR_EEPROM_SIZE, 0xFF);
    if (!key) {
        return image;
    }
    std::memcpy(image.data() + ZMP_AVR_EEPROM_MAGIC_ADDR, ZMP_AVR_EEPROM_MAGIC, 4);
    std::copy(key->begin(), key->end(), image.begin() + ZMP_AVR_EEPROM_KEY_ADDR);
    link::fillRandom({image.data() + ZMP_AVR_EEPROM_SEED_ADDR, 8});
    std::fill_n(image.begin() + ZMP_AVR_EEPROM_BOOTS_ADDR, 4, std::uint8_t{0});
    return image;
}

} // namespace zmp::sim::avr
