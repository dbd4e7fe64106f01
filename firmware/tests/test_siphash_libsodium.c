/* The firmware's SipHash-2-4 (the one the console and the robot both use) against libsodium's
 * crypto_shorthash_siphash24, an independent implementation: random keys, every message length
 * a frame's MAC input can have and beyond (0 to 128 bytes), and one key and MAC input with each
 * of their bits flipped in turn. */
#include "zmp_mac.h"

#include <sodium.h>

#include <stdio.h>
#include <string.h>

static uint64_t sodium_tag(const uint8_t key[16], const uint8_t* data, size_t length) {
    unsigned char out[crypto_shorthash_siphash24_BYTES];
    uint64_t tag = 0;
    size_t i;
    crypto_shorthash_siphash24(out, data, length, key);
    for (i = 0; i < sizeof out; ++i) {
        tag |= (uint64_t)out[i] << (8u * i); /* libsodium writes the tag little-endian */
    }
    return tag;
}

int main(void) {
    uint8_t key[crypto_shorthash_siphash24_KEYBYTES];
    uint8_t message[128];
    int failures = 0;
    int checks = 0;
    int round;
    size_t length, bit;
    if (sodium_init() < 0) {
        fprintf(stderr, "libsodium failed to initialise\n");
        return 1;
    }
    for (round = 0; round < 200; ++round) {
        randombytes_buf(key, sizeof key);
        randombytes_buf(message, sizeof message);
        for (length = 0; length <= sizeof message; ++length) {
            ++checks;
            if (zmp_siphash24(key, message, length) != sodium_tag(key, message, length)) {
                ++failures;
                fprintf(stderr, "round %d, length %u: tags differ\n", round, (unsigned)length);
            }
        }
    }
    randombytes_buf(key, sizeof key);
    randombytes_buf(message, sizeof message);
    for (bit = 0; bit < 8 * (sizeof key + 58); ++bit) {
        uint8_t k[sizeof key];
        uint8_t m[58]; /* the longest MAC input: context and a 39-byte payload */
        memcpy(k, key, sizeof k);
        memcpy(m, message, sizeof m);
        if (bit < 8 * sizeof key) {
            k[bit / 8] ^= (uint8_t)(1u << (bit % 8));
        } else {
            m[(bit - 8 * sizeof key) / 8] ^= (uint8_t)(1u << (bit % 8));
        }
        ++checks;
        if (zmp_siphash24(k, m, sizeof m) != sodium_tag(k, m, sizeof m)) {
            ++failures;
            fprintf(stderr, "bit %u: tags differ\n", (unsigned)bit);
        }
    }
    printf("%d checks against libsodium, %d failures\n", checks, failures);
    return failures == 0 ? 0 : 1;
}
