/*
 * zmp_auth: the authenticated link (docs/protocol.md, "Authentication"). A keyed side puts a
 * SipHash-2-4 tag (zmp_mac.h) on every frame it sends and accepts only frames whose tag
 * verifies under the shared 128-bit key, the session's two nonces (one from each side's HELLO)
 * and the sender's 32-bit frame counter, and whose counter is ahead of the last one accepted:
 * an injected or altered frame fails its tag, a frame from another session fails it under this
 * session's nonces, a frame played again is behind the counter.
 *
 * Portable C99, no allocation, no global state. One zmp_auth per side of a link, shared by its
 * encoder (zmp_encoder.auth) and its decoder (zmp_decoder.auth). The rules layer (zmp_robot on
 * the robot, core/link's Link on the console) decides when a session starts: the console with a
 * fresh nonce in each HELLO it sends, either side on accepting the other's HELLO.
 */
#ifndef ZMP_AUTH_H
#define ZMP_AUTH_H

#include "zmp_mac.h"
#include "zmp_wire.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The type byte of a tagged frame has this bit set; the tag follows the payload. */
#define ZMP_TYPE_TAGGED 0x80u
/* The MAC's input: direction, console nonce, robot nonce, counter's high half, payload. */
#define ZMP_MAC_CONTEXT_SIZE (1 + 2 * ZMP_NONCE_SIZE + 2)

/* Why an authenticated side dropped a CRC-valid frame (counted in zmp_auth_stats). */
enum zmp_auth_verdict {
    ZMP_AUTH_OK = 0,
    ZMP_AUTH_BAD_MAC = 1,       /* the tag does not verify: injected or altered */
    ZMP_AUTH_REPLAYED = 2,      /* a frame of this session accepted before, sent again */
    ZMP_AUTH_STALE = 3,         /* behind the counter, never accepted (too late to act on) */
    ZMP_AUTH_OTHER_SESSION = 4, /* verifies only under an earlier session's nonces */
    ZMP_AUTH_UNTAGGED = 5,      /* no tag, on a keyed side (a HELLO goes to the rules) */
    ZMP_AUTH_NO_KEY = 6         /* a tag, on a side without a key (a HELLO goes to the rules) */
};

/* Counters wrap modulo 2^32. */
typedef struct zmp_auth_stats {
    uint32_t bad_mac;
    uint32_t replayed;
    uint32_t stale;
    uint32_t other_session;
    uint32_t untagged;
    uint32_t no_key;
} zmp_auth_stats;

typedef struct zmp_auth_nonces {
    uint8_t console_nonce[ZMP_NONCE_SIZE];
    uint8_t robot_nonce[ZMP_NONCE_SIZE];
    uint32_t rx_last; /* the peer's last accepted counter in that session */
} zmp_auth_nonces;

/* A console's HELLOs that went unanswered before it said HELLO again (a slow link or a busy
 * robot): an answer to one of them may still come, and what follows it is a genuine session's,
 * counted as other_session rather than as forgeries. The last few are kept. */
#define ZMP_AUTH_UNANSWERED 3

typedef struct zmp_auth {
    uint8_t key[ZMP_MAC_KEY_SIZE];
    uint8_t keyed;
    uint8_t role;  /* this side: ZMP_ROLE_CONSOLE or ZMP_ROLE_ROBOT */
    uint8_t flags; /* internal state bits */
    zmp_auth_nonces current, previous;
    uint8_t unanswered[ZMP_AUTH_UNANSWERED][ZMP_NONCE_SIZE]; /* a console's, newest first */
    uint8_t unanswered_count;
    uint32_t rx_seen;     /* bit i: counter rx_last - i was accepted */
    uint16_t tx_high;     /* this side's counter: tx_high << 16 | the frame's sequence number */
    uint16_t tx_last_seq; /* detects the sequence number's wrap */
    zmp_auth_stats stats;
} zmp_auth;

/* `key` NULL: an unkeyed side (the bench): frames go untagged and tagged frames are refused. */
void zmp_auth_init(zmp_auth* auth, uint8_t role, const uint8_t key[ZMP_MAC_KEY_SIZE]);
/* The console, before each HELLO: a fresh nonce; the session so far becomes the previous one
 * (or, when the last HELLO was never answered, its nonce is kept among the unanswered). */
void zmp_auth_begin(zmp_auth* auth, const uint8_t console_nonce[ZMP_NONCE_SIZE]);
/* Either side, on accepting the peer's HELLO (sequence number `peer_hello_seq`): the session
 * of these nonces starts; the robot's own counter restarts with the HELLO it answers with. */
void zmp_auth_adopt(zmp_auth* auth, const uint8_t console_nonce[ZMP_NONCE_SIZE],
                    const uint8_t robot_nonce[ZMP_NONCE_SIZE], uint16_t peer_hello_seq);
/* Both nonces are known (a HELLO was accepted since the last zmp_auth_begin). */
int zmp_auth_established(const zmp_auth* auth);

/* The tag of an outgoing payload (its type byte with ZMP_TYPE_TAGGED); advances the counter. */
void zmp_auth_seal(zmp_auth* auth, const uint8_t* payload, size_t length,
                   uint8_t tag[ZMP_TAG_SIZE]);

/* The verdict on an incoming CRC-valid frame: `payload` as received (its type byte with the
 * tag bit when `tag` is not NULL), `msg` its unpacked message. Counts the rejections. */
enum zmp_auth_verdict zmp_auth_open(zmp_auth* auth, const uint8_t* payload, size_t length,
                                    const uint8_t* tag, const zmp_message* msg);

#ifdef __cplusplus
}
#endif

#endif /* ZMP_AUTH_H */
