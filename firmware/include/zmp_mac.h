/*
 * zmp_mac: SipHash-2-4 (Aumasson and Bernstein, 2012), the keyed function chosen for the
 * authenticated link of a later protocol version (issue 16): a 128-bit key, a 64-bit tag, no
 * table and no multiplication, so an 8-bit board computes it in a few thousand cycles per
 * frame. Portable C99, no allocation, no global state. Not used on the wire yet.
 */
#ifndef ZMP_MAC_H
#define ZMP_MAC_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ZMP_MAC_KEY_SIZE 16

/* The SipHash-2-4 tag of `length` bytes under `key` (its 16 bytes read little-endian as k0,
 * k1, as the reference implementation does). */
uint64_t zmp_siphash24(const uint8_t key[ZMP_MAC_KEY_SIZE], const uint8_t* data, size_t length);

#ifdef __cplusplus
}
#endif

#endif /* ZMP_MAC_H */
