/* Little-endian field access, independent of the host's byte order (docs/protocol.md). */
#ifndef ZMP_BYTES_H
#define ZMP_BYTES_H

#include <stdint.h>

static inline void zmp_put_u16(uint8_t* p, uint16_t v) {
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

static inline void zmp_put_u32(uint8_t* p, uint32_t v) {
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)((v >> 8) & 0xFFu);
    p[2] = (uint8_t)((v >> 16) & 0xFFu);
    p[3] = (uint8_t)(v >> 24);
}

static inline uint16_t zmp_get_u16(const uint8_t* p) {
    return (uint16_t)((uint16_t)p[0] | (uint16_t)((uint16_t)p[1] << 8));
}

static inline uint32_t zmp_get_u32(const uint8_t* p) {
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

/* Two's complement on the wire; the conversions below do not rely on implementation-defined
 * casts of out-of-range values. */
static inline uint16_t zmp_from_i16(int16_t v) {
    return v < 0 ? (uint16_t)(65536 + (int32_t)v) : (uint16_t)v;
}

static inline int16_t zmp_to_i16(uint16_t v) {
    return v >= 32768u ? (int16_t)((int32_t)v - 65536) : (int16_t)v;
}

#endif /* ZMP_BYTES_H */
