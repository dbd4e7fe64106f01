/* Host test suite of the C99 codec. Oracles: the CRC-32C catalogue check value, the worked
 * frames of docs/protocol.md (computed from the specification by a separate bitwise
 * implementation, not by this codec), and structural properties (round trips, exhaustive bit
 * flips never accepted as a different message). */
#include "zmp_wire.h"

#include "zmp_check.h"

#include <stdio.h>
#include <string.h>

/* ---- worked examples, docs/protocol.md ---- */
static const uint8_t wire_robot_hello[] = {
    0x02, 0x01, 0x01, 0x02, 0x02, 0x06, 0x02, 0x08, 0x07, 0x01, 0x2A, 0x01, 0x01,
    0x03, 0x10, 0x27, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
    0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x05, 0xE2, 0xA3, 0xD9, 0x3B, 0x00};
static const uint8_t wire_sensor[] = {
    0x07, 0x10, 0x02, 0x01, 0x87, 0xD6, 0x12, 0x02, 0x10, 0x01, 0x04, 0x02, 0xF2, 0x01, 0x01,
    0x0A, 0xFF, 0x03, 0x2C, 0x01, 0x2D, 0x01, 0xFF, 0x0F, 0x07, 0x07, 0xE8, 0x03, 0x30, 0xF8,
    0xE8, 0x03, 0x01, 0x01, 0x01, 0x01, 0x01, 0x07, 0x74, 0x14, 0xEE, 0x6D, 0xF6, 0x7E, 0x00};
static const uint8_t wire_sensor_no_positions[] = {
    0x07, 0x10, 0x03, 0x01, 0x97, 0xFD, 0x12, 0x02, 0x08, 0x01, 0x04, 0x02, 0xF2, 0x01, 0x01, 0x0A,
    0xFF, 0x03, 0x2C, 0x01, 0x2D, 0x01, 0xFF, 0x0F, 0x07, 0x05, 0x70, 0x3C, 0xFB, 0x0C, 0x00};
static const uint8_t wire_command[] = {0x03, 0x20, 0x07, 0x09, 0x02, 0x01, 0xE8, 0x03, 0x30,
                                       0xF8, 0xE8, 0x03, 0x01, 0x01, 0x01, 0x01, 0x01, 0x07,
                                       0x8C, 0xEB, 0xC6, 0xFC, 0xC8, 0x57, 0x00};
static const uint8_t wire_hold[] = {0x03, 0x21, 0x08, 0x06, 0x01, 0x32, 0x48, 0x3D, 0x88, 0x00};
static const uint8_t wire_heartbeat_reply[] = {0x02, 0x02, 0x05, 0x02, 0x20, 0xD6, 0x13, 0x02,
                                               0x09, 0x06, 0x01, 0x0B, 0xBD, 0xAD, 0xCC, 0x00};
static const uint8_t wire_error[] = {0x03, 0x03, 0x01, 0x03, 0x01, 0x01, 0x01, 0x0C, 0x6E, 0x65,
                                     0x65, 0x64, 0x20, 0x76, 0x31, 0x8E, 0x48, 0xD3, 0x4A, 0x00};

static zmp_message robot_hello(void) {
    zmp_message m;
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_HELLO;
    m.body.hello.version_major = 2;
    m.body.hello.version_minor = 0;
    m.body.hello.role = ZMP_ROLE_ROBOT;
    m.body.hello.sensor_count = 8;
    m.body.hello.joint_count = 7;
    m.body.hello.capabilities = ZMP_CAP_SERVO_POSITIONS;
    m.body.hello.robot_id = 42;
    m.body.hello.period_us = 10000;
    return m;
}

static const uint16_t example_forces[8] = {512, 498, 0, 1023, 300, 301, 4095, 7};

static zmp_message sensor_frame(void) {
    static const int16_t positions[7] = {1000, -2000, 1000, 0, 0, 0, 5236};
    zmp_message m;
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_SENSOR;
    m.seq = 0x0102;
    m.body.sensor.time_us = 1234567;
    m.body.sensor.status = ZMP_STATUS_SERVO_POSITIONS;
    memcpy(m.body.sensor.forces, example_forces, sizeof example_forces);
    memcpy(m.body.sensor.positions, positions, sizeof positions);
    return m;
}

static zmp_message joint_command(void) {
    static const int16_t targets[7] = {1000, -2000, 1000, 0, 0, 0, -5236};
    zmp_message m;
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_JOINT_COMMAND;
    m.seq = 7;
    m.body.command.answers_seq = 0x0102;
    memcpy(m.body.command.targets, targets, sizeof targets);
    return m;
}

static zmp_message error_report(void) {
    zmp_message m;
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_ERROR;
    m.seq = 1;
    m.body.error.code = ZMP_ERR_VERSION_MISMATCH;
    m.body.error.detail = 1;
    m.body.error.text_len = 7;
    memcpy(m.body.error.text, "need v1", 7);
    return m;
}

static int encodes_to(const zmp_message* m, const uint8_t* expected, size_t n) {
    uint8_t out[ZMP_MAX_ENCODED];
    size_t written = zmp_encode(m, out, sizeof out);
    return written == n && memcmp(out, expected, n) == 0;
}

/* Feeds bytes one at a time; returns the number of messages decoded, the last in *last. */
static int feed(zmp_decoder* d, const uint8_t* bytes, size_t n, zmp_message* last) {
    int messages = 0;
    size_t i;
    zmp_message m;
    for (i = 0; i < n; ++i) {
        if (zmp_decoder_feed(d, bytes[i], &m) == ZMP_DECODE_MESSAGE) {
            ++messages;
            if (last) {
                *last = m;
            }
        }
    }
    return messages;
}

static void synced(zmp_decoder* d) {
    zmp_message ignored;
    zmp_decoder_init(d);
    zmp_decoder_feed(d, 0x00, &ignored);
}

static int same_payload(const zmp_message* a, const zmp_message* b) {
    uint8_t pa[ZMP_MAX_PAYLOAD];
    uint8_t pb[ZMP_MAX_PAYLOAD];
    size_t na = zmp_pack(a, pa);
    size_t nb = zmp_pack(b, pb);
    return na != 0 && na == nb && memcmp(pa, pb, na) == 0;
}

static void test_crc_catalogue_value(void) {
    /* CRC-32C/ISCSI "check" value of the CRC catalogue. */
    CHECK(zmp_crc32c((const uint8_t*)"123456789", 9) == 0xE3069283u);
    CHECK(zmp_crc32c(NULL, 0) == 0x00000000u);
}

static void test_worked_examples_encode(void) {
    zmp_message m = robot_hello();
    CHECK(encodes_to(&m, wire_robot_hello, sizeof wire_robot_hello));
    m = sensor_frame();
    CHECK(encodes_to(&m, wire_sensor, sizeof wire_sensor));
    m = sensor_frame();
    m.seq = 0x0103;
    m.body.sensor.time_us = 1244567;
    m.body.sensor.status = ZMP_STATUS_HOLD_ACTIVE;
    CHECK(encodes_to(&m, wire_sensor_no_positions, sizeof wire_sensor_no_positions));
    m = joint_command();
    CHECK(encodes_to(&m, wire_command, sizeof wire_command));
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_HOLD;
    m.seq = 8;
    m.body.hold.mode = ZMP_HOLD_ENGAGE;
    CHECK(encodes_to(&m, wire_hold, sizeof wire_hold));
    memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_HEARTBEAT;
    m.seq = 0x0200;
    m.body.heartbeat.time_us = 1300000;
    m.body.heartbeat.echo_seq = 9;
    m.body.heartbeat.flags = ZMP_HEARTBEAT_REPLY;
    CHECK(encodes_to(&m, wire_heartbeat_reply, sizeof wire_heartbeat_reply));
    m = error_report();
    CHECK(encodes_to(&m, wire_error, sizeof wire_error));
}

static void test_worked_examples_decode(void) {
    zmp_decoder d;
    zmp_message m;
    int j;
    synced(&d);
    CHECK(feed(&d, wire_sensor, sizeof wire_sensor, &m) == 1);
    CHECK(m.type == ZMP_MSG_SENSOR && m.seq == 0x0102);
    CHECK(m.body.sensor.time_us == 1234567u);
    CHECK(memcmp(m.body.sensor.forces, example_forces, sizeof example_forces) == 0);
    CHECK(m.body.sensor.positions[1] == -2000 && m.body.sensor.positions[6] == 5236);
    CHECK(feed(&d, wire_sensor_no_positions, sizeof wire_sensor_no_positions, &m) == 1);
    CHECK(m.body.sensor.status == ZMP_STATUS_HOLD_ACTIVE);
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        CHECK(m.body.sensor.positions[j] == 0);
    }
    CHECK(feed(&d, wire_command, sizeof wire_command, &m) == 1);
    CHECK(m.type == ZMP_MSG_JOINT_COMMAND && m.body.command.answers_seq == 0x0102);
    CHECK(m.body.command.targets[6] == -5236);
    CHECK(feed(&d, wire_error, sizeof wire_error, &m) == 1);
    CHECK(m.type == ZMP_MSG_ERROR && m.body.error.text_len == 7);
    CHECK(memcmp(m.body.error.text, "need v1", 7) == 0);
    CHECK(d.stats.crc_failures == 0 && d.stats.framing_errors == 0);
}

static void test_round_trip_every_type(void) {
    zmp_message sent[6];
    zmp_encoder e;
    zmp_decoder d;
    uint8_t out[ZMP_MAX_ENCODED];
    int i;
    sent[0] = robot_hello();
    sent[1] = sensor_frame();
    sent[2] = joint_command();
    sent[3] = error_report();
    memset(&sent[4], 0, sizeof sent[4]);
    sent[4].type = ZMP_MSG_HOLD;
    sent[4].body.hold.mode = ZMP_HOLD_RELEASE;
    memset(&sent[5], 0, sizeof sent[5]);
    sent[5].type = ZMP_MSG_HEARTBEAT;
    sent[5].body.heartbeat.time_us = 0xFFFFFFFFu;
    zmp_encoder_init(&e, 65533);
    zmp_decoder_init(&d); /* hunting: the encoder's lead-in delimiter syncs it */
    for (i = 0; i < 6; ++i) {
        zmp_message got;
        size_t n = zmp_encoder_write(&e, &sent[i], out, sizeof out);
        CHECK(n > 0);
        CHECK(feed(&d, out, n, &got) == 1);
        CHECK(got.seq == (uint16_t)(65533u + (unsigned)i));
        CHECK(same_payload(&got, &sent[i]));
    }
    CHECK(d.stats.seq_gaps == 0 && d.stats.frames == 6); /* across the 16-bit wrap */
}

static void test_invalid_messages_are_not_encoded(void) {
    uint8_t out[ZMP_MAX_ENCODED];
    zmp_message m = error_report();
    zmp_encoder e;
    m.body.error.text_len = ZMP_ERROR_TEXT_MAX + 1;
    CHECK(zmp_encode(&m, out, sizeof out) == 0);
    m = robot_hello();
    m.body.hello.role = 3;
    CHECK(zmp_encode(&m, out, sizeof out) == 0);
    m.type = 0x55;
    CHECK(zmp_encode(&m, out, sizeof out) == 0);
    m = sensor_frame();
    CHECK(zmp_encode(&m, out, sizeof wire_sensor - 1) == 0); /* too small a buffer */
    zmp_encoder_init(&e, 5);
    m.type = 0x55;
    CHECK(zmp_encoder_write(&e, &m, out, sizeof out) == 0);
    CHECK(e.next_seq == 5 && e.started == 0); /* nothing written, nothing consumed */
}

/* Every single and every double bit flip of a frame is rejected (never a different message
 * accepted), and the frame that follows it still decodes unless the flip hit the delimiter. */
static void test_bit_flips_never_accepted(void) {
    uint8_t wire[2 * sizeof wire_sensor];
    const size_t n = sizeof wire_sensor;
    const size_t bits = 8 * n;
    size_t a;
    size_t b;
    zmp_message original = sensor_frame();
    int accepted_wrong = 0;
    int next_lost_without_delimiter_hit = 0;
    for (a = 0; a < bits; ++a) {
        for (b = a; b < bits; ++b) {
            zmp_decoder d;
            zmp_message m;
            size_t i;
            int got_next = 0;
            memcpy(wire, wire_sensor, n);
            memcpy(wire + n, wire_sensor, n);
            wire[a / 8] ^= (uint8_t)(1u << (a % 8));
            if (b != a) {
                wire[b / 8] ^= (uint8_t)(1u << (b % 8));
            }
            synced(&d);
            for (i = 0; i < 2 * n; ++i) {
                if (zmp_decoder_feed(&d, wire[i], &m) == ZMP_DECODE_MESSAGE) {
                    if (i < n - 1 || !same_payload(&m, &original)) {
                        ++accepted_wrong; /* a message from the corrupted frame */
                    } else {
                        got_next = 1;
                    }
                }
            }
            if (!got_next && a / 8 != n - 1 && b / 8 != n - 1) {
                ++next_lost_without_delimiter_hit;
            }
        }
    }
    CHECK(accepted_wrong == 0);
    CHECK(next_lost_without_delimiter_hit == 0);
}

/* A byte lost anywhere costs that frame only; the next one decodes. */
static void test_dropped_byte_costs_one_frame(void) {
    const size_t n = sizeof wire_command;
    size_t drop;
    for (drop = 0; drop < n; ++drop) {
        uint8_t wire[3 * sizeof wire_command];
        size_t k = 0;
        size_t i;
        zmp_decoder d;
        int got;
        for (i = 0; i < 3 * n; ++i) {
            if (i != n + drop) {
                wire[k++] = wire_command[i % n];
            }
        }
        synced(&d);
        got = feed(&d, wire, k, NULL);
        /* losing a delimiter merges two frames into one rejected frame */
        CHECK(got == (drop == n - 1 ? 1 : 2));
        CHECK(d.stats.resyncs == 1);
    }
}

static void test_garbage_and_overflow(void) {
    uint8_t garbage[600];
    zmp_decoder d;
    zmp_message m;
    size_t i;
    unsigned seed = 12345u;
    for (i = 0; i < sizeof garbage; ++i) {
        seed = seed * 1103515245u + 12345u;
        garbage[i] = (uint8_t)((seed >> 16) | 1u); /* no zeros: one long overflowing frame */
    }
    synced(&d);
    CHECK(feed(&d, garbage, sizeof garbage, NULL) == 0);
    CHECK(feed(&d, wire_hold, sizeof wire_hold, &m) == 0); /* merged with the garbage */
    CHECK(d.stats.framing_errors == 1);
    CHECK(d.stats.bytes_discarded == sizeof garbage + sizeof wire_hold - 1);
    CHECK(feed(&d, wire_hold, sizeof wire_hold, &m) == 1);
    CHECK(m.type == ZMP_MSG_HOLD && m.body.hold.mode == ZMP_HOLD_ENGAGE);
    CHECK(d.stats.resyncs == 1);
}

static void test_hunting_at_start(void) {
    zmp_decoder d;
    zmp_decoder_init(&d);
    /* joined mid-frame: the tail of a frame is dropped silently, the next frame decodes */
    CHECK(feed(&d, wire_sensor + 10, sizeof wire_sensor - 10, NULL) == 0);
    CHECK(d.stats.framing_errors == 0 && d.stats.crc_failures == 0 && d.stats.resyncs == 0);
    CHECK(d.stats.bytes_discarded == sizeof wire_sensor - 11);
    CHECK(feed(&d, wire_sensor, sizeof wire_sensor, NULL) == 1);
}

static void test_sequence_gaps(void) {
    zmp_encoder e;
    zmp_decoder d;
    uint8_t out[ZMP_MAX_ENCODED];
    int i;
    zmp_encoder_init(&e, 100);
    zmp_decoder_init(&d);
    for (i = 0; i < 20; ++i) {
        zmp_message m = joint_command();
        size_t n = zmp_encoder_write(&e, &m, out, sizeof out);
        if (i != 5 && i != 6 && i != 12) { /* three frames never arrive */
            feed(&d, out, n, NULL);
        }
    }
    CHECK(d.stats.seq_gaps == 3);
    CHECK(d.stats.frames == 17);
    {
        /* the peer restarts: its HELLO re-bases the sequence, no gap, no rewind */
        zmp_message h = robot_hello();
        zmp_encoder_init(&e, 0);
        feed(&d, out, zmp_encoder_write(&e, &h, out, sizeof out), NULL);
        h = joint_command();
        feed(&d, out, zmp_encoder_write(&e, &h, out, sizeof out), NULL);
        CHECK(d.stats.seq_gaps == 3 && d.stats.seq_rewinds == 0);
        /* a duplicate is a rewind, not a gap */
        feed(&d, out, zmp_encode(&h, out, sizeof out), NULL);
        CHECK(d.stats.seq_gaps == 3 && d.stats.seq_rewinds == 1);
    }
}

static void test_version_1_hello_is_read_to_be_refused(void) {
    /* docs/protocol.md of version 1: its console HELLO, 17 bytes of payload */
    static const uint8_t v1_hello[] = {0x02, 0x01, 0x01, 0x02, 0x01, 0x04, 0x01, 0x08,
                                       0x07, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
                                       0x01, 0x05, 0x95, 0x14, 0x3A, 0x37, 0x00};
    static const uint8_t v1_payload_as_v2[] = {0x01, 0x00, 0x00, 0x02, 0x00, 0x01, 0x08, 0x07, 0x00,
                                               0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
    zmp_decoder d;
    zmp_message m;
    synced(&d);
    CHECK(feed(&d, v1_hello, sizeof v1_hello, &m) == 1);
    CHECK(m.type == ZMP_MSG_HELLO && m.body.hello.version_major == 1);
    CHECK(m.body.hello.role == ZMP_ROLE_CONSOLE && m.body.hello.nonce[0] == 0);
    /* the short layout from a peer that claims this version is malformed */
    CHECK(zmp_unpack(v1_payload_as_v2, sizeof v1_payload_as_v2, &m) == ZMP_UNPACK_MALFORMED);
}

static void test_unknown_and_malformed(void) {
    /* frames built by hand with a correct CRC: an unknown type, a short hold, a sensor frame
     * whose length disagrees with its positions bit */
    static const uint8_t unknown[] = {0x40, 0x01, 0x00, 0x07};
    static const uint8_t short_hold[] = {0x21, 0x02, 0x00};
    uint8_t bad_sensor[ZMP_MAX_PAYLOAD];
    zmp_message m = sensor_frame();
    zmp_decoder d;
    size_t n = zmp_pack(&m, bad_sensor);
    CHECK(n == ZMP_MAX_PAYLOAD);
    bad_sensor[7] = 0x00; /* clear the positions bit, keep the positions */
    bad_sensor[1] = 0x03;
    CHECK(zmp_unpack(unknown, sizeof unknown, &m) == ZMP_UNPACK_UNKNOWN_TYPE);
    CHECK(zmp_unpack(short_hold, sizeof short_hold, &m) == ZMP_UNPACK_MALFORMED);
    CHECK(zmp_unpack(bad_sensor, n, &m) == ZMP_UNPACK_MALFORMED);
    CHECK(zmp_unpack(unknown, 2, &m) == ZMP_UNPACK_MALFORMED);
    {
        /* through the decoder: wrap each payload in a frame by hand (CRC, COBS) */
        static const uint8_t framed_unknown[] = {0x03, 0x40, 0x01, 0x06, 0x07, 0, 0, 0, 0, 0x00};
        uint8_t f[sizeof framed_unknown];
        uint32_t crc = zmp_crc32c(unknown, sizeof unknown);
        memcpy(f, framed_unknown, sizeof f);
        f[5] = (uint8_t)(crc & 0xFF);
        f[6] = (uint8_t)((crc >> 8) & 0xFF);
        f[7] = (uint8_t)((crc >> 16) & 0xFF);
        f[8] = (uint8_t)(crc >> 24);
        /* the CRC of this payload has no zero byte (checked), so the COBS form above holds */
        CHECK(f[5] && f[6] && f[7] && f[8]);
        synced(&d);
        CHECK(feed(&d, f, sizeof f, NULL) == 0);
        CHECK(d.stats.unknown_types == 1 && d.stats.frames == 1 && d.stats.resyncs == 0);
    }
}

static void test_footprint(void) {
    /* docs/protocol.md states these; a robot board's compiler may pack them tighter */
    printf("sizeof(zmp_decoder) = %u, sizeof(zmp_encoder) = %u, sizeof(zmp_message) = %u\n",
           (unsigned)sizeof(zmp_decoder), (unsigned)sizeof(zmp_encoder),
           (unsigned)sizeof(zmp_message));
    CHECK(sizeof(zmp_decoder) <= 112);
    CHECK(sizeof(zmp_encoder) <= 16);
    CHECK(sizeof(zmp_message) <= 48);
}

int main(void) {
    test_crc_catalogue_value();
    test_worked_examples_encode();
    test_worked_examples_decode();
    test_round_trip_every_type();
    test_invalid_messages_are_not_encoded();
    test_bit_flips_never_accepted();
    test_dropped_byte_costs_one_frame();
    test_garbage_and_overflow();
    test_hunting_at_start();
    test_sequence_gaps();
    test_unknown_and_malformed();
    test_version_1_hello_is_read_to_be_refused();
    test_footprint();
    return check_summary();
}
