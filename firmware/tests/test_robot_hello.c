/* The robot's HELLO reaches a console that opened the line a moment ago (docs/protocol.md,
 * "Framing"): such a console's decoder hunts, discarding bytes up to the first 0x00, so the
 * answer to its HELLO must follow a delimiter of its own. The AVR board, which cannot see the
 * line open, lost the first answer to a console that opened within 100 ms of its boot HELLO.
 * The consoles here are fresh decoders (hunting), as the console's is on opening. */
#include "zmp_check.h"
#include "zmp_robot.h"

#include <string.h>

typedef struct line {
    uint8_t bytes[512];
    size_t length;
} line;

static uint16_t board_status(void* context) {
    (void)context;
    return 0;
}

static void board_sample(void* context, uint16_t forces[ZMP_SENSOR_COUNT],
                         int16_t positions[ZMP_JOINT_COUNT]) {
    (void)context;
    memset(forces, 0, ZMP_SENSOR_COUNT * sizeof forces[0]);
    memset(positions, 0, ZMP_JOINT_COUNT * sizeof positions[0]);
}

static void board_targets(void* context, const int16_t targets[ZMP_JOINT_COUNT]) {
    (void)context;
    (void)targets;
}

static void board_hold(void* context) {
    (void)context;
}

static void board_write(void* context, const uint8_t* bytes, size_t length) {
    line* l = (line*)context;
    if (l->length + length <= sizeof l->bytes) {
        memcpy(l->bytes + l->length, bytes, length);
        l->length += length;
    }
}

static uint32_t board_clock(void* context) {
    (void)context;
    return 5; /* 5 ms after boot: all of it within the AVR board's 100 ms */
}

/* Feeds `n` bytes to `d`; the number of messages of `type` and role robot decoded. */
static int robot_hellos(zmp_decoder* d, const uint8_t* bytes, size_t n) {
    int hellos = 0;
    size_t i;
    zmp_message msg;
    for (i = 0; i < n; ++i) {
        if (zmp_decoder_feed(d, bytes[i], &msg) == ZMP_DECODE_MESSAGE &&
            msg.type == ZMP_MSG_HELLO && msg.body.hello.role == ZMP_ROLE_ROBOT) {
            ++hellos;
        }
    }
    return hellos;
}

static size_t console_hello(uint8_t* out, size_t capacity) {
    zmp_encoder e;
    zmp_message msg;
    zmp_encoder_init(&e, 0);
    memset(&msg, 0, sizeof msg);
    msg.type = ZMP_MSG_HELLO;
    msg.body.hello.version_major = ZMP_WIRE_VERSION_MAJOR;
    msg.body.hello.version_minor = ZMP_WIRE_VERSION_MINOR;
    msg.body.hello.role = ZMP_ROLE_CONSOLE;
    msg.body.hello.sensor_count = ZMP_SENSOR_COUNT;
    msg.body.hello.joint_count = ZMP_JOINT_COUNT;
    return zmp_encoder_write(&e, &msg, out, capacity);
}

static void test_the_answer_to_a_console_that_just_opened_the_line(void) {
    line l;
    zmp_board board;
    zmp_robot_config config;
    zmp_robot robot;
    zmp_decoder console;
    uint8_t hello[ZMP_MAX_ENCODED];
    size_t hello_length;
    size_t before;
    int j;
    memset(&l, 0, sizeof l);
    memset(&board, 0, sizeof board);
    memset(&config, 0, sizeof config);
    board.context = &l;
    board.status = board_status;
    board.sample = board_sample;
    board.set_targets = board_targets;
    board.hold_posture = board_hold;
    board.uart_write = board_write;
    board.clock_ms = board_clock;
    config.robot_id = 0x5A4D5041;
    config.period_us = 10000;
    config.period_step_us = 10000;
    config.command_timeout_ms = 500;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        config.min_target[j] = -15000;
        config.max_target[j] = 15000;
    }
    CHECK(zmp_robot_init(&robot, &config, &board) == 0);

    /* The boot HELLO, before any console listens. */
    zmp_robot_announce(&robot);
    CHECK(l.length > 0);

    /* A console opens the line now: its decoder hunts from the next byte on. */
    zmp_decoder_init(&console);
    before = l.length;
    hello_length = console_hello(hello, sizeof hello);
    CHECK(hello_length > 0);
    zmp_robot_receive(&robot, hello, hello_length);
    CHECK(zmp_robot_streaming(&robot));
    CHECK(l.length > before);
    CHECK(l.bytes[before] == 0x00); /* the lead-in */
    CHECK(robot_hellos(&console, l.bytes + before, l.length - before) == 1);

    /* And again for a console that opens after the robot has been streaming (a second HELLO
     * answered right after a SENSOR frame). */
    zmp_robot_period(&robot);
    zmp_decoder_init(&console);
    before = l.length;
    zmp_robot_receive(&robot, hello, hello_length);
    CHECK(robot_hellos(&console, l.bytes + before, l.length - before) == 1);
    CHECK(robot.stats.bytes_sent == l.length); /* the lead-ins are counted as sent */
}

int main(void) {
    test_the_answer_to_a_console_that_just_opened_the_line();
    return check_summary();
}
