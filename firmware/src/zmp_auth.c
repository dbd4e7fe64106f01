/* The authenticated link (docs/protocol.md, "Authentication"): tags, session nonces, counters. */
#include "zmp_auth.h"

#include "zmp_bytes.h"
#include "zmp_wire.h"

#include <string.h>

enum {
    ESTABLISHED = 0x01, /* current holds both nonces of an accepted HELLO */
    HAVE_PREVIOUS = 0x02,
    TX_STARTED = 0x04, /* tx_last_seq is meaningful */
    USED = 0x08,       /* a frame after the HELLO was accepted in the current session */
    BEGUN = 0x10       /* the console has said HELLO with current.console_nonce */
};

/* How far behind the last accepted counter a frame is still known to have been accepted. */
#define SEEN_WINDOW 32u

static const uint8_t zero_nonce[ZMP_NONCE_SIZE] = {0};

void zmp_auth_init(zmp_auth* a, uint8_t role, const uint8_t key[ZMP_MAC_KEY_SIZE]) {
    memset(a, 0, sizeof *a);
    a->role = role;
    if (key != NULL) {
        memcpy(a->key, key, ZMP_MAC_KEY_SIZE);
        a->keyed = 1;
    }
}

/* The previous session is the last one that carried frames: HELLOs answered twice (a console
 * repeating its HELLO before the answer came) do not push it out. */
static void keep_previous(zmp_auth* a) {
    if ((a->flags & (ESTABLISHED | USED)) == (ESTABLISHED | USED)) {
        a->previous = a->current;
        a->flags |= HAVE_PREVIOUS;
    }
    a->flags &= (uint8_t)~USED;
}

/* The console's last HELLO went unanswered: its nonce goes first among the unanswered. */
static void keep_unanswered(zmp_auth* a) {
    if ((a->flags & (BEGUN | ESTABLISHED)) != BEGUN) {
        return;
    }
    memmove(a->unanswered[1], a->unanswered[0], (ZMP_AUTH_UNANSWERED - 1) * ZMP_NONCE_SIZE);
    memcpy(a->unanswered[0], a->current.console_nonce, ZMP_NONCE_SIZE);
    if (a->unanswered_count < ZMP_AUTH_UNANSWERED) {
        ++a->unanswered_count;
    }
}

void zmp_auth_begin(zmp_auth* a, const uint8_t console_nonce[ZMP_NONCE_SIZE]) {
    keep_unanswered(a);
    keep_previous(a);
    memset(&a->current, 0, sizeof a->current);
    memcpy(a->current.console_nonce, console_nonce, ZMP_NONCE_SIZE);
    a->flags &= (uint8_t) ~(ESTABLISHED | TX_STARTED); /* the HELLO is the counter's base */
    a->flags |= BEGUN;
    a->tx_high = 0;
}

void zmp_auth_adopt(zmp_auth* a, const uint8_t console_nonce[ZMP_NONCE_SIZE],
                    const uint8_t robot_nonce[ZMP_NONCE_SIZE], uint16_t peer_hello_seq) {
    keep_previous(a);
    memcpy(a->current.console_nonce, console_nonce, ZMP_NONCE_SIZE);
    memcpy(a->current.robot_nonce, robot_nonce, ZMP_NONCE_SIZE);
    a->current.rx_last = peer_hello_seq; /* the peer's HELLO counts with high half 0 */
    a->rx_seen = 1u;
    a->flags |= ESTABLISHED;
    if (a->role == ZMP_ROLE_ROBOT) {
        a->flags &= (uint8_t)~TX_STARTED; /* the robot's answering HELLO is its base */
        a->tx_high = 0;
    }
}

int zmp_auth_established(const zmp_auth* a) {
    return (a->flags & ESTABLISHED) != 0;
}

/* SipHash-2-4 over direction || console nonce || robot nonce || counter high half || payload:
 * the tag binds the frame to its sender's direction (no reflection), its session (no replay
 * across sessions) and its full 32-bit counter (the wire carries the low 16 bits as seq). */
static uint64_t mac(const zmp_auth* a, uint8_t direction, const uint8_t* console_nonce,
                    const uint8_t* robot_nonce, uint16_t high, const uint8_t* payload,
                    size_t length) {
    uint8_t input[ZMP_MAC_CONTEXT_SIZE + ZMP_MAX_PAYLOAD];
    input[0] = direction;
    memcpy(input + 1, console_nonce, ZMP_NONCE_SIZE);
    memcpy(input + 1 + ZMP_NONCE_SIZE, robot_nonce, ZMP_NONCE_SIZE);
    zmp_put_u16(input + 1 + 2 * ZMP_NONCE_SIZE, high);
    memcpy(input + ZMP_MAC_CONTEXT_SIZE, payload, length);
    return zmp_siphash24(a->key, input, ZMP_MAC_CONTEXT_SIZE + length);
}

static void put_tag(uint8_t* out, uint64_t tag) {
    zmp_put_u32(out, (uint32_t)(tag & 0xFFFFFFFFu));
    zmp_put_u32(out + 4, (uint32_t)(tag >> 32));
}

/* Compares without an early exit, so the time taken says nothing about where a forgery
 * first differs. */
static int tag_equal(uint64_t expected, const uint8_t* tag) {
    uint8_t want[ZMP_TAG_SIZE];
    uint8_t diff = 0;
    size_t i;
    put_tag(want, expected);
    for (i = 0; i < ZMP_TAG_SIZE; ++i) {
        diff = (uint8_t)(diff | (want[i] ^ tag[i]));
    }
    return diff == 0;
}

void zmp_auth_seal(zmp_auth* a, const uint8_t* payload, size_t length, uint8_t tag[ZMP_TAG_SIZE]) {
    const uint16_t seq = zmp_get_u16(payload + 1);
    if ((a->flags & TX_STARTED) != 0 && seq < a->tx_last_seq) {
        ++a->tx_high; /* the 16-bit sequence number wrapped: the counter goes on */
    }
    a->tx_last_seq = seq;
    a->flags |= TX_STARTED;
    put_tag(tag, mac(a, a->role, a->current.console_nonce, a->current.robot_nonce, a->tx_high,
                     payload, length));
}

/* The 32-bit counter nearest the last accepted one whose low half is `seq`. */
static uint32_t extend(uint32_t last, uint16_t seq) {
    const uint16_t low = (uint16_t)(last & 0xFFFFu);
    uint32_t value = (last & 0xFFFF0000u) | seq;
    if (seq < low && (uint16_t)(low - seq) >= 0x8000u) {
        value += 0x10000u; /* wrapped forward */
    } else if (seq > low && (uint16_t)(seq - low) > 0x8000u && value >= 0x10000u) {
        value -= 0x10000u; /* from before the last wrap */
    }
    return value;
}

static int verifies(const zmp_auth* a, const zmp_auth_nonces* n, uint8_t direction,
                    const uint8_t* payload, size_t length, const uint8_t* tag, uint32_t* counter) {
    *counter = extend(n->rx_last, zmp_get_u16(payload + 1));
    return tag_equal(mac(a, direction, n->console_nonce, n->robot_nonce, (uint16_t)(*counter >> 16),
                         payload, length),
                     tag);
}

static enum zmp_auth_verdict count(zmp_auth* a, enum zmp_auth_verdict v) {
    switch (v) {
    case ZMP_AUTH_BAD_MAC:
        ++a->stats.bad_mac;
        break;
    case ZMP_AUTH_REPLAYED:
        ++a->stats.replayed;
        break;
    case ZMP_AUTH_STALE:
        ++a->stats.stale;
        break;
    case ZMP_AUTH_OTHER_SESSION:
        ++a->stats.other_session;
        break;
    case ZMP_AUTH_UNTAGGED:
        ++a->stats.untagged;
        break;
    case ZMP_AUTH_NO_KEY:
        ++a->stats.no_key;
        break;
    case ZMP_AUTH_OK:
        break;
    }
    return v;
}

/* A verified frame's counter against the session's: ahead is accepted (and remembered), the
 * last SEEN_WINDOW accepted ones are replays, anything else behind is stale. */
static enum zmp_auth_verdict check_counter(zmp_auth* a, uint32_t counter) {
    const uint32_t last = a->current.rx_last;
    if (counter > last) {
        const uint32_t shift = counter - last;
        a->rx_seen = shift >= SEEN_WINDOW ? 1u : (a->rx_seen << shift) | 1u;
        a->current.rx_last = counter;
        a->flags |= USED;
        return ZMP_AUTH_OK;
    }
    /* (uint32_t)1u: an AVR's unsigned int has 16 bits, and a replay 16 to 31 frames old read
     * as stale there. */
    if (last - counter < SEEN_WINDOW && (a->rx_seen & ((uint32_t)1u << (last - counter))) != 0) {
        return count(a, ZMP_AUTH_REPLAYED);
    }
    return count(a, ZMP_AUTH_STALE);
}

/* A genuine robot HELLO answering one of the console's unanswered HELLOs: the session it starts
 * becomes the previous one, so that its frames, still on their way, are known for another
 * session's and not taken for forgeries. */
static enum zmp_auth_verdict answers_unanswered(zmp_auth* a, const zmp_hello* h, uint16_t seq) {
    uint8_t i;
    for (i = 0; i < a->unanswered_count; ++i) {
        if (memcmp(h->peer_nonce, a->unanswered[i], ZMP_NONCE_SIZE) == 0) {
            memcpy(a->previous.console_nonce, a->unanswered[i], ZMP_NONCE_SIZE);
            memcpy(a->previous.robot_nonce, h->nonce, ZMP_NONCE_SIZE);
            a->previous.rx_last = seq;
            a->flags |= HAVE_PREVIOUS;
            break;
        }
    }
    return count(a, ZMP_AUTH_OTHER_SESSION);
}

/* A peer's HELLO: its tag is under the nonces it carries (a console's, before it knows the
 * robot's, under its own and zeros), so the rules can start the session it names. */
static enum zmp_auth_verdict open_hello(zmp_auth* a, const uint8_t* payload, size_t length,
                                        const uint8_t* tag, const zmp_hello* h) {
    const uint8_t peer = a->role == ZMP_ROLE_ROBOT ? ZMP_ROLE_CONSOLE : ZMP_ROLE_ROBOT;
    const uint8_t* console_nonce = peer == ZMP_ROLE_CONSOLE ? h->nonce : h->peer_nonce;
    const uint8_t* robot_nonce = peer == ZMP_ROLE_CONSOLE ? zero_nonce : h->nonce;
    const int established = (a->flags & ESTABLISHED) != 0;
    if (!tag_equal(mac(a, peer, console_nonce, robot_nonce, 0, payload, length), tag)) {
        return count(a, ZMP_AUTH_BAD_MAC);
    }
    if (peer == ZMP_ROLE_CONSOLE) {
        /* A console never says HELLO twice with one nonce: the same one again is a replay. */
        if ((established && memcmp(h->nonce, a->current.console_nonce, ZMP_NONCE_SIZE) == 0) ||
            ((a->flags & HAVE_PREVIOUS) != 0 &&
             memcmp(h->nonce, a->previous.console_nonce, ZMP_NONCE_SIZE) == 0)) {
            return count(a, ZMP_AUTH_REPLAYED);
        }
        return ZMP_AUTH_OK;
    }
    /* A robot's HELLO answers one console HELLO: it must name the nonce of the last one. */
    if (memcmp(h->peer_nonce, a->current.console_nonce, ZMP_NONCE_SIZE) != 0) {
        return answers_unanswered(a, h, zmp_get_u16(payload + 1));
    }
    if (established && memcmp(h->nonce, a->current.robot_nonce, ZMP_NONCE_SIZE) == 0) {
        return count(a, ZMP_AUTH_REPLAYED);
    }
    return ZMP_AUTH_OK;
}

enum zmp_auth_verdict zmp_auth_open(zmp_auth* a, const uint8_t* payload, size_t length,
                                    const uint8_t* tag, const zmp_message* msg) {
    const uint8_t peer = a->role == ZMP_ROLE_ROBOT ? ZMP_ROLE_CONSOLE : ZMP_ROLE_ROBOT;
    uint32_t counter = 0;
    if (msg->type == ZMP_MSG_HELLO && (tag == NULL || !a->keyed)) {
        return ZMP_AUTH_OK; /* keyed against unkeyed: the HELLO rules refuse it in words */
    }
    if (!a->keyed) {
        return tag == NULL ? ZMP_AUTH_OK : count(a, ZMP_AUTH_NO_KEY);
    }
    if (tag == NULL) {
        return count(a, ZMP_AUTH_UNTAGGED);
    }
    if (msg->type == ZMP_MSG_HELLO) {
        return open_hello(a, payload, length, tag, &msg->body.hello);
    }
    if ((a->flags & ESTABLISHED) != 0 &&
        verifies(a, &a->current, peer, payload, length, tag, &counter)) {
        return check_counter(a, counter);
    }
    if ((a->flags & HAVE_PREVIOUS) != 0 &&
        verifies(a, &a->previous, peer, payload, length, tag, &counter)) {
        return count(a, ZMP_AUTH_OTHER_SESSION);
    }
    return count(a, ZMP_AUTH_BAD_MAC);
}
