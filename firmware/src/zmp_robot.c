/* The robot's rules (docs/protocol.md, "The robot's rules"), once: every board and the
 * simulator run this file. */
#include "zmp_robot.h"

#include <string.h>

enum {
    STREAMING = 0x01,      /* a console completed the handshake */
    HOLDING = 0x02,        /* HOLD_ACTIVE */
    TIMED_OUT = 0x04,      /* COMMAND_TIMEOUT: the watchdog engaged the hold */
    FALL_REPORTED = 0x08,  /* the board's FALLEN was seen and reported */
    AWAITING_ANSWER = 0x10 /* the last SENSOR frame is not answered yet (lock-step) */
};

#define ZMP_STR2(x) #x
#define ZMP_STR(x) ZMP_STR2(x)

static uint32_t now_ms(const zmp_robot* r) {
    return r->board->clock_ms(r->board->context);
}

static void set_flag(zmp_robot* r, uint8_t flag, int on) {
    r->flags = on ? (uint8_t)(r->flags | flag) : (uint8_t)(r->flags & ~flag);
}

static void notify(const zmp_robot* r, enum zmp_robot_event event, uint32_t value, const char* text,
                   size_t text_length) {
    if (r->board->event != NULL) {
        r->board->event(r->board->context, event, value, text, text_length);
    }
}

/* `plain`: untagged even when keyed, only to refuse a console of another major version (it
 * could not read a tag). */
static void send_frame(zmp_robot* r, zmp_message* msg, int plain) {
    uint8_t out[ZMP_MAX_ENCODED];
    const size_t n = plain ? zmp_encoder_write_plain(&r->encoder, msg, out, sizeof out)
                           : zmp_encoder_write(&r->encoder, msg, out, sizeof out);
    if (n == 0) {
        return; /* nothing this file builds is invalid; a board's bad reading is not sent */
    }
    if (msg->type == ZMP_MSG_SENSOR) {
        r->last_sensor_seq = msg->seq;
    }
    ++r->stats.frames_sent;
    r->stats.bytes_sent += (uint32_t)n;
    r->board->uart_write(r->board->context, out, n);
}

static void send(zmp_robot* r, zmp_message* msg) {
    send_frame(r, msg, 0);
}

/* At most ZMP_ROBOT_ERROR_BUDGET reports in any second: error_ms is a ring of the last ones'
 * times, and the oldest must be a second old (a sliding window, not a fixed one). */
static void report_frame(zmp_robot* r, uint8_t code, uint8_t detail, uint16_t ref_seq,
                         const char* text, int plain) {
    zmp_message msg;
    const uint32_t now = now_ms(r);
    size_t length = strlen(text);
    if (r->errors_logged == ZMP_ROBOT_ERROR_BUDGET &&
        (uint32_t)(now - r->error_ms[r->error_next]) < 1000u) {
        ++r->stats.errors_suppressed;
        return;
    }
    r->error_ms[r->error_next] = now;
    r->error_next = (uint8_t)((r->error_next + 1u) % ZMP_ROBOT_ERROR_BUDGET);
    if (r->errors_logged < ZMP_ROBOT_ERROR_BUDGET) {
        ++r->errors_logged;
    }
    ++r->stats.errors_sent;
    memset(&msg, 0, sizeof msg);
    msg.type = ZMP_MSG_ERROR;
    msg.body.error.code = code;
    msg.body.error.detail = detail;
    msg.body.error.ref_seq = ref_seq;
    if (length > ZMP_ERROR_TEXT_MAX) {
        length = ZMP_ERROR_TEXT_MAX;
    }
    msg.body.error.text_len = (uint8_t)length;
    memcpy(msg.body.error.text, text, length);
    send_frame(r, &msg, plain);
}

static void report(zmp_robot* r, uint8_t code, uint8_t detail, uint16_t ref_seq, const char* text) {
    report_frame(r, code, detail, ref_seq, text, 0);
}

static void engage_hold(zmp_robot* r, int by_watchdog) {
    set_flag(r, HOLDING, 1);
    if (by_watchdog) {
        set_flag(r, TIMED_OUT, 1);
    }
    r->board->hold_posture(r->board->context);
    if (by_watchdog) {
        notify(r, ZMP_EVENT_COMMAND_TIMEOUT, r->config.command_timeout_ms, NULL, 0);
    } else {
        notify(r, ZMP_EVENT_HOLD_ENGAGED, 0, NULL, 0);
    }
}

/* A period a console asks is taken when it is a whole number of the board's steps, from one
 * step to one second; the robot's HELLO then says what it runs at. */
static int period_allowed(const zmp_robot_config* c, uint32_t period_us) {
    return period_us >= c->period_step_us && period_us <= ZMP_ROBOT_MAX_PERIOD_US &&
           period_us % c->period_step_us == 0u;
}

int zmp_robot_init(zmp_robot* r, const zmp_robot_config* config, const zmp_board* board) {
    int j;
    if (config->period_step_us == 0u || !period_allowed(config, config->period_us) ||
        board == NULL || board->status == NULL || board->sample == NULL ||
        board->set_targets == NULL || board->hold_posture == NULL || board->uart_write == NULL ||
        board->clock_ms == NULL || (config->keyed && board->random == NULL)) {
        return -1;
    }
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        if (config->min_target[j] > config->max_target[j]) {
            return -1;
        }
    }
    memset(r, 0, sizeof *r);
    r->config = *config;
    r->board = board;
    zmp_encoder_init(&r->encoder, 0);
    zmp_decoder_init(&r->decoder);
    zmp_auth_init(&r->auth, ZMP_ROLE_ROBOT, config->keyed ? config->key : NULL);
    r->encoder.auth = &r->auth;
    r->decoder.auth = &r->auth;
    r->last_console_ms = now_ms(r);
    return 0;
}

static void hello_frame(zmp_robot* r, int plain) {
    zmp_message msg;
    if (r->encoder.started) {
        /* A lone delimiter before every HELLO (docs/protocol.md, "Framing"), not only the
         * encoder's before the first frame: a console that opened the line a moment ago hunts
         * for a 0x00, and without one the HELLO answering its own would be lost to the hunt (a
         * board that cannot see the line open and spoke within the last 100 ms: the AVR board
         * at boot). Receivers ignore the empty frame it makes. */
        const uint8_t lead_in = 0x00;
        ++r->stats.bytes_sent;
        r->board->uart_write(r->board->context, &lead_in, 1);
    }
    memset(&msg, 0, sizeof msg);
    msg.type = ZMP_MSG_HELLO;
    msg.body.hello.version_major = ZMP_WIRE_VERSION_MAJOR;
    msg.body.hello.version_minor = ZMP_WIRE_VERSION_MINOR;
    msg.body.hello.role = ZMP_ROLE_ROBOT;
    msg.body.hello.sensor_count = ZMP_SENSOR_COUNT;
    msg.body.hello.joint_count = ZMP_JOINT_COUNT;
    msg.body.hello.capabilities = r->config.reports_positions ? ZMP_CAP_SERVO_POSITIONS : 0u;
    msg.body.hello.robot_id = r->config.robot_id;
    msg.body.hello.period_us = r->config.period_us;
    send_frame(r, &msg, plain);
}

void zmp_robot_announce(zmp_robot* r) {
    hello_frame(r, 0);
}

static void on_hello(zmp_robot* r, const zmp_message* m) {
    const zmp_hello* h = &m->body.hello;
    if (h->role != ZMP_ROLE_CONSOLE) {
        return; /* another robot's HELLO echoed back: not a console */
    }
    if (h->version_major != ZMP_WIRE_VERSION_MAJOR) {
        /* Untagged: a console of another version reads the refusal whatever its key. */
        set_flag(r, STREAMING, 0);
        hello_frame(r, 1);
        report_frame(r, ZMP_ERR_VERSION_MISMATCH, ZMP_WIRE_VERSION_MAJOR, m->seq,
                     "robot speaks v" ZMP_STR(ZMP_WIRE_VERSION_MAJOR), 1);
        notify(r, ZMP_EVENT_REFUSED_VERSION, h->version_major, NULL, 0);
        return;
    }
    if (h->sensor_count != ZMP_SENSOR_COUNT || h->joint_count != ZMP_JOINT_COUNT) {
        const int sensors = h->sensor_count != ZMP_SENSOR_COUNT;
        set_flag(r, STREAMING, 0);
        zmp_robot_announce(r);
        report(r, ZMP_ERR_COUNT_MISMATCH, sensors ? 0u : 1u, m->seq,
               sensors ? "robot has " ZMP_STR(ZMP_SENSOR_COUNT) " sensors"
                       : "robot has " ZMP_STR(ZMP_JOINT_COUNT) " joints");
        notify(r, ZMP_EVENT_REFUSED_COUNTS, sensors ? 0u : 1u, NULL, 0);
        return;
    }
    if (m->tagged != r->auth.keyed) {
        /* A keyed robot never obeys an unauthenticated console, and an unkeyed one cannot check
         * a tag: neither streams; the refusal says which side lacks the key. */
        const uint8_t console_keyed = m->tagged;
        set_flag(r, STREAMING, 0);
        zmp_robot_announce(r);
        report(r, ZMP_ERR_KEY_MISMATCH, console_keyed, m->seq,
               console_keyed ? "robot has no key" : "robot needs a key");
        notify(r, ZMP_EVENT_REFUSED_KEY, console_keyed, NULL, 0);
        return;
    }
    if (r->auth.keyed) {
        uint8_t robot_nonce[ZMP_NONCE_SIZE];
        r->board->random(r->board->context, robot_nonce, sizeof robot_nonce);
        zmp_auth_adopt(&r->auth, h->nonce, robot_nonce, m->seq);
    }
    if (h->period_us != 0u && period_allowed(&r->config, h->period_us)) {
        r->config.period_us = h->period_us;
    }
    zmp_robot_announce(r);
    set_flag(r, STREAMING, 1);
    set_flag(r, AWAITING_ANSWER, 0);
    notify(r, ZMP_EVENT_CONSOLE_HELLO, r->config.period_us, NULL, 0);
}

static void on_command(zmp_robot* r, const zmp_message* m) {
    int16_t targets[ZMP_JOINT_COUNT];
    const uint32_t now = now_ms(r);
    int j;
    if ((r->flags & STREAMING) == 0) {
        ++r->stats.commands_ignored;
        report(r, ZMP_ERR_NOT_READY, 0, m->seq, "hello first");
        return;
    }
    if (m->body.command.answers_seq == r->last_sensor_seq) {
        set_flag(r, AWAITING_ANSWER, 0);
    }
    if ((r->flags & HOLDING) != 0) {
        ++r->stats.commands_ignored;
        return;
    }
    ++r->stats.commands_applied;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        const int16_t t = m->body.command.targets[j];
        const int16_t lo = r->config.min_target[j];
        const int16_t hi = r->config.max_target[j];
        targets[j] = t < lo ? lo : (t > hi ? hi : t);
        if (targets[j] == t) {
            continue;
        }
        /* Clamped, and reported once a second per joint (detail: the joint). */
        ++r->stats.targets_clamped;
        if ((r->out_of_range_seen & (1u << j)) == 0 ||
            (uint32_t)(now - r->out_of_range_ms[j]) >= 1000u) {
            r->out_of_range_seen = (uint8_t)(r->out_of_range_seen | (1u << j));
            r->out_of_range_ms[j] = now;
            report(r, ZMP_ERR_OUT_OF_RANGE, (uint8_t)j, m->seq, "target clamped");
        }
    }
    r->board->set_targets(r->board->context, targets);
}

static void on_hold(zmp_robot* r, const zmp_message* m) {
    set_flag(r, AWAITING_ANSWER, 0);
    if (m->body.hold.mode == ZMP_HOLD_ENGAGE) {
        if ((r->flags & HOLDING) == 0) {
            engage_hold(r, 0);
        }
        return;
    }
    if ((r->flags & HOLDING) != 0) {
        set_flag(r, HOLDING | TIMED_OUT, 0);
        notify(r, ZMP_EVENT_HOLD_RELEASED, 0, NULL, 0);
    }
}

static void on_heartbeat(zmp_robot* r, const zmp_message* m) {
    zmp_message reply;
    if ((m->body.heartbeat.flags & ZMP_HEARTBEAT_REPLY) != 0) {
        return; /* a reply needs nothing */
    }
    memset(&reply, 0, sizeof reply);
    reply.type = ZMP_MSG_HEARTBEAT;
    reply.body.heartbeat.time_us = now_ms(r) * 1000u; /* wraps modulo 2^32 like the clock */
    reply.body.heartbeat.echo_seq = m->seq;
    reply.body.heartbeat.flags = ZMP_HEARTBEAT_REPLY;
    send(r, &reply);
}

static void handle(zmp_robot* r, const zmp_message* m) {
    r->last_console_ms = now_ms(r); /* any valid frame feeds the watchdog */
    switch (m->type) {
    case ZMP_MSG_HELLO:
        on_hello(r, m);
        break;
    case ZMP_MSG_JOINT_COMMAND:
        on_command(r, m);
        break;
    case ZMP_MSG_HOLD:
        on_hold(r, m);
        break;
    case ZMP_MSG_HEARTBEAT:
        on_heartbeat(r, m);
        break;
    case ZMP_MSG_ERROR:
        notify(r, ZMP_EVENT_CONSOLE_ERROR, m->body.error.code, m->body.error.text,
               m->body.error.text_len);
        break;
    default:
        break; /* a SENSOR frame cannot come from a console */
    }
}

void zmp_robot_receive(zmp_robot* r, const uint8_t* bytes, size_t length) {
    zmp_message msg;
    size_t i;
    for (i = 0; i < length; ++i) {
        const enum zmp_decode_result result = zmp_decoder_feed(&r->decoder, bytes[i], &msg);
        if (result == ZMP_DECODE_MESSAGE) {
            handle(r, &msg);
        } else if (result == ZMP_DECODE_REJECTED && r->decoder.verdict == ZMP_AUTH_BAD_MAC &&
                   msg.type == ZMP_MSG_HELLO && msg.body.hello.role == ZMP_ROLE_CONSOLE &&
                   ((r->flags & STREAMING) == 0 ||
                    (uint32_t)(now_ms(r) - r->last_console_ms) >= r->config.command_timeout_ms)) {
            /* A console's HELLO under another key (counted as bad_mac): say who we are, under
             * our key, so that the console sees our HELLO fail its tag and can name the cause
             * rather than wait for a robot that looks dead (docs/protocol.md, "Another key").
             * Only with no console in session (none, or silent for the watchdog's time): a
             * forged HELLO does not disturb one. */
            zmp_robot_announce(r);
        }
    }
}

static void report_fall(zmp_robot* r) {
    /* The protocol has no code for a fall: an ERROR OTHER whose text says why. */
    char text[ZMP_ERROR_TEXT_MAX + 1] = "fell: ";
    const char* cause =
        r->board->fall_cause != NULL ? r->board->fall_cause(r->board->context) : NULL;
    const size_t prefix = strlen(text);
    size_t n = cause != NULL ? strlen(cause) : 0u;
    if (n > ZMP_ERROR_TEXT_MAX - prefix) {
        n = ZMP_ERROR_TEXT_MAX - prefix;
    }
    memcpy(text + prefix, cause != NULL ? cause : "", n);
    text[prefix + n] = '\0';
    if ((r->flags & HOLDING) == 0) {
        engage_hold(r, 0);
    }
    notify(r, ZMP_EVENT_FELL, 0, cause, cause != NULL ? strlen(cause) : 0u);
    report(r, ZMP_ERR_OTHER, 0, 0, cause != NULL ? text : "fell");
}

void zmp_robot_period(zmp_robot* r) {
    zmp_robot_period_sampled(r, now_ms(r));
}

void zmp_robot_period_sampled(zmp_robot* r, uint32_t sampled_ms) {
    zmp_message msg;
    const uint16_t board_status = r->board->status(r->board->context);
    const uint32_t now = now_ms(r);
    if ((board_status & ZMP_STATUS_FALLEN) != 0) {
        if ((r->flags & FALL_REPORTED) == 0) {
            set_flag(r, FALL_REPORTED, 1);
            report_fall(r);
        }
    } else {
        set_flag(r, FALL_REPORTED, 0); /* stood up again: a later fall is reported again */
    }
    if ((r->flags & STREAMING) == 0) {
        return;
    }
    if ((r->flags & HOLDING) == 0 &&
        (uint32_t)(now - r->last_console_ms) >= r->config.command_timeout_ms) {
        engage_hold(r, 1);
    }
    memset(&msg, 0, sizeof msg);
    msg.type = ZMP_MSG_SENSOR;
    r->board->sample(r->board->context, msg.body.sensor.forces, msg.body.sensor.positions);
    msg.body.sensor.time_us = sampled_ms * 1000u; /* the sample's instant, not the send's */
    msg.body.sensor.status =
        (uint16_t)((board_status &
                    (ZMP_STATUS_FALLEN | ZMP_STATUS_SERVO_FAULT | ZMP_STATUS_SENSOR_FAULT)) |
                   zmp_robot_status(r) |
                   (r->config.reports_positions ? ZMP_STATUS_SERVO_POSITIONS : 0u));
    ++r->stats.sensor_frames;
    set_flag(r, AWAITING_ANSWER, 1);
    send(r, &msg);
}

int zmp_robot_streaming(const zmp_robot* r) {
    return (r->flags & STREAMING) != 0;
}

int zmp_robot_holding(const zmp_robot* r) {
    return (r->flags & HOLDING) != 0;
}

int zmp_robot_timed_out(const zmp_robot* r) {
    return (r->flags & TIMED_OUT) != 0;
}

int zmp_robot_awaiting_answer(const zmp_robot* r) {
    return (r->flags & (STREAMING | AWAITING_ANSWER)) == (STREAMING | AWAITING_ANSWER);
}

uint32_t zmp_robot_period_us(const zmp_robot* r) {
    return r->config.period_us;
}

uint16_t zmp_robot_status(const zmp_robot* r) {
    uint16_t s = 0;
    if ((r->flags & HOLDING) != 0) {
        s |= ZMP_STATUS_HOLD_ACTIVE;
    }
    if ((r->flags & TIMED_OUT) != 0) {
        s |= ZMP_STATUS_COMMAND_TIMEOUT;
    }
    return s;
}
