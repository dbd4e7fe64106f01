/* Host test suite of the authenticated link (zmp_auth.h). Oracles: frames computed by a separate
 * implementation of SipHash-2-4, CRC-32C and COBS written from their specifications (the worked
 * examples of docs/protocol.md, "Authentication"), and the rejection of every frame that was
 * injected, altered, replayed, delayed or taken from another session, each by its reason. */
#include "zmp_auth.h"
#include "zmp_wire.h"

#include "zmp_check.h"

#include <stdio.h>
#include <string.h>

static const uint8_t key[16] = {0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07,
                                0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E, 0x0F};
static const uint8_t console_nonce[8] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08};
static const uint8_t robot_nonce[8] = {0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7, 0xA8};
/* Another key, for a stranger's frames (16 bytes: a key is read whole). */
static const uint8_t other_key[16] = {0xF0, 0xE1, 0xD2, 0xC3, 0xB4, 0xA5, 0x96, 0x87,
                                      0x78, 0x69, 0x5A, 0x4B, 0x3C, 0x2D, 0x1E, 0x0F};

/* ---- worked examples, docs/protocol.md ("Authentication"), lead-in not included ---- */
static const uint8_t wire_console_hello[] = {
    0x02, 0x81, 0x01, 0x02, 0x02, 0x04, 0x01, 0x08, 0x07, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
    0x01, 0x09, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
    0x01, 0x0D, 0x63, 0xDE, 0xCA, 0x17, 0x33, 0x61, 0x62, 0xB4, 0x89, 0xC6, 0x7F, 0xE5, 0x00};
static const uint8_t wire_robot_hello[] = {
    0x02, 0x81, 0x01, 0x02, 0x02, 0x06, 0x02, 0x08, 0x07, 0x01, 0x2A, 0x01, 0x01, 0x03, 0x10, 0x27,
    0x01, 0x1A, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7, 0xA8, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06,
    0x07, 0x08, 0x15, 0x66, 0x61, 0xF0, 0xBF, 0x82, 0xF4, 0x4C, 0xD3, 0x03, 0xEA, 0x17, 0x00};
/* JOINT_COMMAND seq 7 in that session, the counter's high half 0, then 1 */
static const uint8_t wire_command[] = {0x03, 0xA0, 0x07, 0x09, 0x02, 0x01, 0xE8, 0x03, 0x30,
                                       0xF8, 0xE8, 0x03, 0x01, 0x01, 0x01, 0x01, 0x01, 0x0F,
                                       0x8C, 0xEB, 0x39, 0x8D, 0xAA, 0xEF, 0x0B, 0x15, 0xF9,
                                       0xB6, 0xB4, 0x0F, 0x58, 0x5A, 0x00};
static const uint8_t wire_command_high1[] = {0x03, 0xA0, 0x07, 0x09, 0x02, 0x01, 0xE8, 0x03, 0x30,
                                             0xF8, 0xE8, 0x03, 0x01, 0x01, 0x01, 0x01, 0x01, 0x0F,
                                             0x8C, 0xEB, 0x69, 0x3F, 0xC2, 0x38, 0x0A, 0xCA, 0x48,
                                             0x79, 0xB8, 0x76, 0xA2, 0x4D, 0x00};

static zmp_message hello(uint8_t role) {
    zmp_message m;
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_HELLO;
    m.body.hello.version_major = ZMP_WIRE_VERSION_MAJOR;
    m.body.hello.role = role;
    m.body.hello.sensor_count = ZMP_SENSOR_COUNT;
    m.body.hello.joint_count = ZMP_JOINT_COUNT;
    if (role == ZMP_ROLE_ROBOT) {
        m.body.hello.capabilities = ZMP_CAP_SERVO_POSITIONS;
        m.body.hello.robot_id = 42;
        m.body.hello.period_us = 10000;
    }
    return m;
}

static zmp_message command(void) {
    static const int16_t targets[7] = {1000, -2000, 1000, 0, 0, 0, -5236};
    zmp_message m;
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_JOINT_COMMAND;
    m.body.command.answers_seq = 0x0102;
    memcpy(m.body.command.targets, targets, sizeof targets);
    return m;
}

/* One side of a link: its authenticator, encoder and decoder. */
typedef struct side {
    zmp_auth auth;
    zmp_encoder encoder;
    zmp_decoder decoder;
} side;

static void side_init(side* s, uint8_t role, const uint8_t* k, uint16_t first_seq) {
    zmp_auth_init(&s->auth, role, k);
    zmp_encoder_init(&s->encoder, first_seq);
    zmp_decoder_init(&s->decoder);
    s->encoder.auth = &s->auth;
    s->decoder.auth = &s->auth;
    s->encoder.started = 1; /* no lead-in: the frames compare with the worked examples */
    {
        static const uint8_t delimiter = 0x00;
        zmp_message m;
        zmp_decoder_feed(&s->decoder, delimiter, &m); /* ends the decoder's hunt */
    }
}

/* Feeds a frame; returns the last result, the message in *m. */
static enum zmp_decode_result feed(side* s, const uint8_t* bytes, size_t n, zmp_message* m) {
    enum zmp_decode_result r = ZMP_DECODE_PENDING;
    size_t i;
    for (i = 0; i < n; ++i) {
        enum zmp_decode_result now = zmp_decoder_feed(&s->decoder, bytes[i], m);
        if (now != ZMP_DECODE_PENDING) {
            r = now;
        }
    }
    return r;
}

static size_t write(side* s, zmp_message* m, uint8_t out[ZMP_MAX_ENCODED]) {
    return zmp_encoder_write(&s->encoder, m, out, ZMP_MAX_ENCODED);
}

/* A console and a robot with one session: the worked examples' nonces. */
static void handshake(side* console, side* robot) {
    uint8_t out[ZMP_MAX_ENCODED];
    zmp_message m = hello(ZMP_ROLE_CONSOLE);
    zmp_message got;
    size_t n;
    side_init(console, ZMP_ROLE_CONSOLE, key, 0);
    side_init(robot, ZMP_ROLE_ROBOT, key, 0);
    zmp_auth_begin(&console->auth, console_nonce);
    n = write(console, &m, out);
    CHECK(n == sizeof wire_console_hello && memcmp(out, wire_console_hello, n) == 0);
    CHECK(feed(robot, out, n, &got) == ZMP_DECODE_MESSAGE && got.tagged);
    zmp_auth_adopt(&robot->auth, got.body.hello.nonce, robot_nonce, got.seq);
    m = hello(ZMP_ROLE_ROBOT);
    n = write(robot, &m, out);
    CHECK(n == sizeof wire_robot_hello && memcmp(out, wire_robot_hello, n) == 0);
    CHECK(feed(console, out, n, &got) == ZMP_DECODE_MESSAGE);
    CHECK(memcmp(got.body.hello.peer_nonce, console_nonce, 8) == 0);
    zmp_auth_adopt(&console->auth, console_nonce, got.body.hello.nonce, got.seq);
    CHECK(zmp_auth_established(&console->auth) && zmp_auth_established(&robot->auth));
}

static void test_worked_examples(void) {
    side console, robot;
    uint8_t out[ZMP_MAX_ENCODED];
    zmp_message m = command();
    zmp_message got;
    size_t n;
    handshake(&console, &robot);
    console.encoder.next_seq = 7;
    n = write(&console, &m, out);
    CHECK(n == sizeof wire_command && memcmp(out, wire_command, n) == 0);
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
    CHECK(got.type == ZMP_MSG_JOINT_COMMAND && got.body.command.targets[6] == -5236);
}

static void test_altered_and_injected_frames_fail_the_tag(void) {
    side console, robot, stranger;
    uint8_t out[ZMP_MAX_ENCODED];
    uint8_t payload[ZMP_MAX_FRAME];
    zmp_message m = command();
    zmp_message got;
    size_t n, length, bit;
    uint32_t rejected = 0;
    handshake(&console, &robot);
    /* Altered: every single bit of a tagged payload flipped, the CRC made to match again. */
    n = write(&console, &m, out);
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
    m = command();
    {
        zmp_auth copy = console.auth;
        uint16_t seq = console.encoder.next_seq;
        length = zmp_pack(&m, payload);
        payload[1] = (uint8_t)(seq & 0xFF);
        payload[2] = (uint8_t)(seq >> 8);
        payload[0] |= ZMP_TYPE_TAGGED;
        zmp_auth_seal(&copy, payload, length, payload + length);
        length += ZMP_TAG_SIZE;
    }
    for (bit = 8; bit < 8 * length; ++bit) { /* the type byte's flips are other types */
        uint8_t frame[ZMP_MAX_FRAME];
        uint8_t cobs[ZMP_MAX_ENCODED];
        size_t i, o = 1, code_at = 0;
        uint8_t code = 1;
        uint32_t crc;
        memcpy(frame, payload, length);
        frame[bit / 8] ^= (uint8_t)(1u << (bit % 8));
        crc = zmp_crc32c(frame, length);
        for (i = 0; i < 4; ++i) {
            frame[length + i] = (uint8_t)(crc >> (8 * i));
        }
        for (i = 0; i < length + 4; ++i) { /* COBS, as the specification states it */
            if (frame[i] == 0) {
                cobs[code_at] = code;
                code_at = o++;
                code = 1;
            } else {
                cobs[o++] = frame[i];
                ++code;
            }
        }
        cobs[code_at] = code;
        cobs[o++] = 0x00;
        CHECK(feed(&robot, cobs, o, &got) != ZMP_DECODE_MESSAGE);
        if (robot.decoder.verdict == ZMP_AUTH_BAD_MAC) {
            ++rejected;
        }
    }
    CHECK(rejected == robot.auth.stats.bad_mac);
    CHECK(robot.auth.stats.bad_mac + robot.decoder.stats.malformed >= 8 * length - 8);
    CHECK(robot.auth.stats.bad_mac > 8 * (length - ZMP_HEADER_SIZE));
    /* Injected: a well-formed frame under another key. */
    side_init(&stranger, ZMP_ROLE_CONSOLE, other_key, 50);
    stranger.auth.current = console.auth.current;
    zmp_auth_adopt(&stranger.auth, console_nonce, robot_nonce, 0);
    m = command();
    n = write(&stranger, &m, out);
    {
        const uint32_t before = robot.auth.stats.bad_mac;
        CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_REJECTED);
        CHECK(robot.decoder.verdict == ZMP_AUTH_BAD_MAC && robot.auth.stats.bad_mac == before + 1);
    }
    /* The genuine console goes on. */
    m = command();
    n = write(&console, &m, out);
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
}

static void test_replayed_and_stale_frames(void) {
    side console, robot;
    uint8_t first[ZMP_MAX_ENCODED], late[ZMP_MAX_ENCODED], out[ZMP_MAX_ENCODED];
    zmp_message m = command();
    zmp_message got;
    size_t n_first, n_late, n;
    handshake(&console, &robot);
    n_first = write(&console, &m, first);
    CHECK(feed(&robot, first, n_first, &got) == ZMP_DECODE_MESSAGE);
    /* the same frame again, at once and after others: replayed */
    CHECK(feed(&robot, first, n_first, &got) == ZMP_DECODE_REJECTED);
    CHECK(robot.decoder.verdict == ZMP_AUTH_REPLAYED && robot.auth.stats.replayed == 1);
    m = command();
    n_late = write(&console, &m, late); /* held back by an attacker ... */
    m = command();
    n = write(&console, &m, out);
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
    CHECK(feed(&robot, first, n_first, &got) == ZMP_DECODE_REJECTED);
    CHECK(robot.auth.stats.replayed == 2);
    /* ... and delivered after a later one: never accepted, behind the counter: stale */
    CHECK(feed(&robot, late, n_late, &got) == ZMP_DECODE_REJECTED);
    CHECK(robot.decoder.verdict == ZMP_AUTH_STALE && robot.auth.stats.stale == 1);
    /* the console's HELLO of this session again: replayed */
    CHECK(feed(&robot, wire_console_hello, sizeof wire_console_hello, &got) == ZMP_DECODE_REJECTED);
    CHECK(robot.decoder.verdict == ZMP_AUTH_REPLAYED && robot.auth.stats.replayed == 3);
    /* the robot's HELLO of this session again, at the console: replayed */
    CHECK(feed(&console, wire_robot_hello, sizeof wire_robot_hello, &got) == ZMP_DECODE_REJECTED);
    CHECK(console.decoder.verdict == ZMP_AUTH_REPLAYED && console.auth.stats.replayed == 1);
    CHECK(robot.auth.stats.bad_mac == 0 && robot.decoder.stats.seq_rewinds == 0);
}

static void test_counter_wraps_past_16_bits(void) {
    side console, robot;
    uint8_t out[ZMP_MAX_ENCODED];
    zmp_message got;
    int i;
    handshake(&console, &robot);
    /* 70000 frames: the sequence number wraps, the 32-bit counter goes on on both sides */
    for (i = 0; i < 70000; ++i) {
        zmp_message m = command();
        const size_t n = write(&console, &m, out);
        if (feed(&robot, out, n, &got) != ZMP_DECODE_MESSAGE) {
            CHECK(0);
            break;
        }
    }
    CHECK(robot.auth.current.rx_last == 70000u);
    {
        /* the worked example whose counter's high half is 1: seq 7 after one wrap */
        side c2, r2;
        handshake(&c2, &r2);
        r2.auth.current.rx_last = 0x10000u + 6u;
        CHECK(feed(&r2, wire_command_high1, sizeof wire_command_high1, &got) == ZMP_DECODE_MESSAGE);
        CHECK(feed(&r2, wire_command, sizeof wire_command, &got) == ZMP_DECODE_REJECTED);
    }
}

static void test_other_session(void) {
    side console, robot;
    uint8_t old[ZMP_MAX_ENCODED], out[ZMP_MAX_ENCODED];
    static const uint8_t console_nonce2[8] = {9, 9, 9, 9, 9, 9, 9, 9};
    static const uint8_t robot_nonce2[8] = {7, 7, 7, 7, 7, 7, 7, 7};
    zmp_message m = command();
    zmp_message got;
    size_t n_old, n;
    handshake(&console, &robot);
    n_old = write(&console, &m, old);
    CHECK(feed(&robot, old, n_old, &got) == ZMP_DECODE_MESSAGE);
    /* a new session: the console says HELLO again with a fresh nonce */
    zmp_auth_begin(&console.auth, console_nonce2);
    m = hello(ZMP_ROLE_CONSOLE);
    n = write(&console, &m, out);
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
    zmp_auth_adopt(&robot.auth, got.body.hello.nonce, robot_nonce2, got.seq);
    /* the robot's HELLO of the first session, at the console now waiting for another */
    CHECK(feed(&console, wire_robot_hello, sizeof wire_robot_hello, &got) == ZMP_DECODE_REJECTED);
    CHECK(console.decoder.verdict == ZMP_AUTH_OTHER_SESSION);
    m = hello(ZMP_ROLE_ROBOT);
    n = write(&robot, &m, out);
    CHECK(feed(&console, out, n, &got) == ZMP_DECODE_MESSAGE);
    zmp_auth_adopt(&console.auth, console_nonce2, got.body.hello.nonce, got.seq);
    /* a command of the first session, played back in the second */
    CHECK(feed(&robot, old, n_old, &got) == ZMP_DECODE_REJECTED);
    CHECK(robot.decoder.verdict == ZMP_AUTH_OTHER_SESSION && robot.auth.stats.other_session == 1);
    /* the first session's console HELLO: a replay of an old nonce */
    CHECK(feed(&robot, wire_console_hello, sizeof wire_console_hello, &got) == ZMP_DECODE_REJECTED);
    CHECK(robot.decoder.verdict == ZMP_AUTH_REPLAYED);
    m = command();
    n = write(&console, &m, out);
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
}

/* The console says HELLO again before the robot's answer came (a slow link, a busy board): the
 * robot answers both, and the first session's frames, still on their way, are another
 * session's, not forgeries. */
static void test_answer_to_an_unanswered_hello(void) {
    side console, robot;
    uint8_t sensor1[ZMP_MAX_ENCODED], out[ZMP_MAX_ENCODED];
    static const uint8_t console_nonce2[8] = {9, 9, 9, 9, 9, 9, 9, 9};
    static const uint8_t robot_nonce2[8] = {7, 7, 7, 7, 7, 7, 7, 7};
    zmp_message m = hello(ZMP_ROLE_CONSOLE);
    zmp_message got;
    size_t n, n_sensor1;
    side_init(&console, ZMP_ROLE_CONSOLE, key, 0);
    side_init(&robot, ZMP_ROLE_ROBOT, key, 0);
    zmp_auth_begin(&console.auth, console_nonce);
    n = write(&console, &m, out);
    CHECK(n == sizeof wire_console_hello && memcmp(out, wire_console_hello, n) == 0);
    /* the robot answers the first HELLO (the worked example) and streams in that session ... */
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
    zmp_auth_adopt(&robot.auth, got.body.hello.nonce, robot_nonce, got.seq);
    m = hello(ZMP_ROLE_ROBOT);
    n = write(&robot, &m, out);
    CHECK(n == sizeof wire_robot_hello && memcmp(out, wire_robot_hello, n) == 0);
    m = command(); /* any frame type: the tag does not depend on it */
    n_sensor1 = write(&robot, &m, sensor1);
    /* ... while the console, tired of waiting, said HELLO again with a fresh nonce */
    zmp_auth_begin(&console.auth, console_nonce2);
    m = hello(ZMP_ROLE_CONSOLE);
    n = write(&console, &m, out);
    /* the first answer and its frame arrive: another session's, not forgeries */
    CHECK(feed(&console, wire_robot_hello, sizeof wire_robot_hello, &got) == ZMP_DECODE_REJECTED);
    CHECK(console.decoder.verdict == ZMP_AUTH_OTHER_SESSION);
    CHECK(feed(&console, sensor1, n_sensor1, &got) == ZMP_DECODE_REJECTED);
    CHECK(console.decoder.verdict == ZMP_AUTH_OTHER_SESSION);
    CHECK(console.auth.stats.other_session == 2 && console.auth.stats.bad_mac == 0);
    CHECK(!zmp_auth_established(&console.auth));
    /* the second answer starts the session the console waits for */
    CHECK(feed(&robot, out, n, &got) == ZMP_DECODE_MESSAGE);
    zmp_auth_adopt(&robot.auth, got.body.hello.nonce, robot_nonce2, got.seq);
    m = hello(ZMP_ROLE_ROBOT);
    n = write(&robot, &m, out);
    CHECK(feed(&console, out, n, &got) == ZMP_DECODE_MESSAGE);
    zmp_auth_adopt(&console.auth, console_nonce2, got.body.hello.nonce, got.seq);
    m = command();
    n = write(&robot, &m, out);
    CHECK(feed(&console, out, n, &got) == ZMP_DECODE_MESSAGE);
    /* a stranger's frame is still a forgery */
    {
        side stranger;
        side_init(&stranger, ZMP_ROLE_ROBOT, other_key, 90);
        zmp_auth_adopt(&stranger.auth, console_nonce, robot_nonce, 0);
        m = command();
        n = write(&stranger, &m, out);
        CHECK(feed(&console, out, n, &got) == ZMP_DECODE_REJECTED);
        CHECK(console.decoder.verdict == ZMP_AUTH_BAD_MAC && console.auth.stats.bad_mac == 1);
    }
}

static void test_keyed_against_unkeyed(void) {
    side keyed, plain;
    uint8_t out[ZMP_MAX_ENCODED];
    zmp_message m = hello(ZMP_ROLE_CONSOLE);
    zmp_message got;
    size_t n;
    side_init(&keyed, ZMP_ROLE_ROBOT, key, 0);
    side_init(&plain, ZMP_ROLE_CONSOLE, NULL, 0);
    /* an unkeyed console's HELLO reaches a keyed robot's rules, marked untagged ... */
    n = write(&plain, &m, out);
    CHECK(n == 39 + 0 && feed(&keyed, out, n, &got) == ZMP_DECODE_MESSAGE && !got.tagged);
    /* ... its other frames are dropped */
    m = command();
    n = write(&plain, &m, out);
    CHECK(feed(&keyed, out, n, &got) == ZMP_DECODE_REJECTED);
    CHECK(keyed.decoder.verdict == ZMP_AUTH_UNTAGGED && keyed.auth.stats.untagged == 1);
    /* a keyed robot's HELLO reaches an unkeyed console's rules, marked tagged; its other
     * frames are dropped (they cannot be checked) */
    m = hello(ZMP_ROLE_ROBOT);
    n = write(&keyed, &m, out);
    CHECK(feed(&plain, out, n, &got) == ZMP_DECODE_MESSAGE && got.tagged);
    m = command();
    n = write(&keyed, &m, out);
    CHECK(feed(&plain, out, n, &got) == ZMP_DECODE_REJECTED);
    CHECK(plain.decoder.verdict == ZMP_AUTH_NO_KEY && plain.auth.stats.no_key == 1);
}

int main(void) {
    printf("sizeof(zmp_auth) = %u\n", (unsigned)sizeof(zmp_auth));
    test_worked_examples();
    test_altered_and_injected_frames_fail_the_tag();
    test_replayed_and_stale_frames();
    test_counter_wraps_past_16_bits();
    test_other_session();
    test_answer_to_an_unanswered_hello();
    test_keyed_against_unkeyed();
    return check_summary();
}
