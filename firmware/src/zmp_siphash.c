/* SipHash-2-4 as the paper specifies it ("SipHash: a fast short-input PRF", 2012, section 2):
 * four 64-bit words of state initialised from the key and four constants, two rounds per 8-byte
 * message word (the last word carries the length in its top byte), four finalisation rounds. */
#include "zmp_mac.h"

static uint64_t rotl(uint64_t x, unsigned b) {
    return (x << b) | (x >> (64u - b));
}

static uint64_t load64(const uint8_t* p, size_t n) {
    uint64_t v = 0;
    size_t i;
    for (i = 0; i < n; ++i) {
        v |= (uint64_t)p[i] << (8u * i);
    }
    return v;
}

typedef struct sip_state {
    uint64_t v0, v1, v2, v3;
} sip_state;

static void sip_round(sip_state* s) {
    s->v0 += s->v1;
    s->v1 = rotl(s->v1, 13) ^ s->v0;
    s->v0 = rotl(s->v0, 32);
    s->v2 += s->v3;
    s->v3 = rotl(s->v3, 16) ^ s->v2;
    s->v0 += s->v3;
    s->v3 = rotl(s->v3, 21) ^ s->v0;
    s->v2 += s->v1;
    s->v1 = rotl(s->v1, 17) ^ s->v2;
    s->v2 = rotl(s->v2, 32);
}

/* The compression of one message word: c = 2 rounds. */
static void sip_absorb(sip_state* s, uint64_t m) {
    s->v3 ^= m;
    sip_round(s);
    sip_round(s);
    s->v0 ^= m;
}

uint64_t zmp_siphash24(const uint8_t key[ZMP_MAC_KEY_SIZE], const uint8_t* data, size_t length) {
    const uint64_t k0 = load64(key, 8);
    const uint64_t k1 = load64(key + 8, 8);
    const size_t whole = length - length % 8u;
    sip_state s;
    size_t i;
    /* "somepseudorandomlygeneratedbytes", the paper's initialisation constants. */
    s.v0 = k0 ^ 0x736f6d6570736575ull;
    s.v1 = k1 ^ 0x646f72616e646f6dull;
    s.v2 = k0 ^ 0x6c7967656e657261ull;
    s.v3 = k1 ^ 0x7465646279746573ull;
    for (i = 0; i < whole; i += 8u) {
        sip_absorb(&s, load64(data + i, 8));
    }
    sip_absorb(&s, load64(data + whole, length - whole) | ((uint64_t)(length & 0xFFu) << 56));
    /* Finalisation: d = 4 rounds. */
    s.v2 ^= 0xFFu;
    for (i = 0; i < 4u; ++i) {
        sip_round(&s);
    }
    return s.v0 ^ s.v1 ^ s.v2 ^ s.v3;
}
