/* Message payloads: the field layout of docs/protocol.md, "Messages". Every length is fixed by
 * the type (and, for the sensor frame, by its servo-positions bit), so a wrong length is caught
 * even when the CRC happens to match. */
#include "zmp_bytes.h"
#include "zmp_wire.h"

#include <string.h>

enum {
    HELLO_LENGTH = ZMP_HEADER_SIZE + 14 + 2 * ZMP_NONCE_SIZE,
    HEARTBEAT_LENGTH = ZMP_HEADER_SIZE + 7,
    ERROR_MIN_LENGTH = ZMP_HEADER_SIZE + 4,
    SENSOR_LENGTH = ZMP_HEADER_SIZE + 6 + 2 * ZMP_SENSOR_COUNT,
    SENSOR_WITH_POSITIONS_LENGTH = SENSOR_LENGTH + 2 * ZMP_JOINT_COUNT,
    COMMAND_LENGTH = ZMP_HEADER_SIZE + 2 + 2 * ZMP_JOINT_COUNT,
    HOLD_LENGTH = ZMP_HEADER_SIZE + 1
};

static int valid_role(uint8_t role) {
    return role == ZMP_ROLE_CONSOLE || role == ZMP_ROLE_ROBOT;
}

static int valid_hold(uint8_t mode) {
    return mode == ZMP_HOLD_ENGAGE || mode == ZMP_HOLD_RELEASE;
}

static void put_angles(uint8_t* p, const int16_t* angles) {
    int j;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        zmp_put_u16(p + 2 * j, zmp_from_i16(angles[j]));
    }
}

static void get_angles(const uint8_t* p, int16_t* angles) {
    int j;
    for (j = 0; j < ZMP_JOINT_COUNT; ++j) {
        angles[j] = zmp_to_i16(zmp_get_u16(p + 2 * j));
    }
}

size_t zmp_pack(const zmp_message* msg, uint8_t payload[ZMP_MAX_PAYLOAD]) {
    uint8_t* p = payload + ZMP_HEADER_SIZE;
    int i;
    payload[0] = msg->type;
    zmp_put_u16(payload + 1, msg->seq);
    switch (msg->type) {
    case ZMP_MSG_HELLO: {
        const zmp_hello* h = &msg->body.hello;
        if (!valid_role(h->role)) {
            return 0;
        }
        p[0] = h->version_major;
        p[1] = h->version_minor;
        p[2] = h->role;
        p[3] = h->sensor_count;
        p[4] = h->joint_count;
        p[5] = h->capabilities;
        zmp_put_u32(p + 6, h->robot_id);
        zmp_put_u32(p + 10, h->period_us);
        memcpy(p + 14, h->nonce, ZMP_NONCE_SIZE);
        memcpy(p + 14 + ZMP_NONCE_SIZE, h->peer_nonce, ZMP_NONCE_SIZE);
        return HELLO_LENGTH;
    }
    case ZMP_MSG_HEARTBEAT: {
        const zmp_heartbeat* h = &msg->body.heartbeat;
        zmp_put_u32(p, h->time_us);
        zmp_put_u16(p + 4, h->echo_seq);
        p[6] = h->flags;
        return HEARTBEAT_LENGTH;
    }
    case ZMP_MSG_ERROR: {
        const zmp_error_report* e = &msg->body.error;
        if (e->text_len > ZMP_ERROR_TEXT_MAX) {
            return 0;
        }
        p[0] = e->code;
        p[1] = e->detail;
        zmp_put_u16(p + 2, e->ref_seq);
        memcpy(p + 4, e->text, e->text_len);
        return (size_t)ERROR_MIN_LENGTH + e->text_len;
    }
    case ZMP_MSG_SENSOR: {
        const zmp_sensor_frame* s = &msg->body.sensor;
        zmp_put_u32(p, s->time_us);
        zmp_put_u16(p + 4, s->status);
        for (i = 0; i < ZMP_SENSOR_COUNT; ++i) {
            zmp_put_u16(p + 6 + 2 * i, s->forces[i]);
        }
        if ((s->status & ZMP_STATUS_SERVO_POSITIONS) == 0) {
            return SENSOR_LENGTH;
        }
        put_angles(payload + SENSOR_LENGTH, s->positions);
        return SENSOR_WITH_POSITIONS_LENGTH;
    }
    case ZMP_MSG_JOINT_COMMAND:
        zmp_put_u16(p, msg->body.command.answers_seq);
        put_angles(p + 2, msg->body.command.targets);
        return COMMAND_LENGTH;
    case ZMP_MSG_HOLD:
        if (!valid_hold(msg->body.hold.mode)) {
            return 0;
        }
        p[0] = msg->body.hold.mode;
        return HOLD_LENGTH;
    default:
        return 0;
    }
}

enum zmp_unpack_result zmp_unpack(const uint8_t* payload, size_t length, zmp_message* msg) {
    const uint8_t* p = payload + ZMP_HEADER_SIZE;
    int i;
    if (length < ZMP_HEADER_SIZE) {
        return ZMP_UNPACK_MALFORMED;
    }
    msg->type = payload[0];
    msg->seq = zmp_get_u16(payload + 1);
    switch (msg->type) {
    case ZMP_MSG_HELLO: {
        zmp_hello* h = &msg->body.hello;
        /* Version 1's HELLO is this one without the nonces: read (its version, to refuse it
         * in words) only from a peer that says it speaks another major version. */
        const int older = length == ZMP_HELLO_V1_LENGTH && p[0] != ZMP_WIRE_VERSION_MAJOR;
        if ((length != HELLO_LENGTH && !older) || !valid_role(p[2])) {
            return ZMP_UNPACK_MALFORMED;
        }
        memset(h->nonce, 0, sizeof h->nonce);
        memset(h->peer_nonce, 0, sizeof h->peer_nonce);
        if (!older) {
            memcpy(h->nonce, p + 14, ZMP_NONCE_SIZE);
            memcpy(h->peer_nonce, p + 14 + ZMP_NONCE_SIZE, ZMP_NONCE_SIZE);
        }
        h->version_major = p[0];
        h->version_minor = p[1];
        h->role = p[2];
        h->sensor_count = p[3];
        h->joint_count = p[4];
        h->capabilities = p[5];
        h->robot_id = zmp_get_u32(p + 6);
        h->period_us = zmp_get_u32(p + 10);
        return ZMP_UNPACK_OK;
    }
    case ZMP_MSG_HEARTBEAT: {
        zmp_heartbeat* h = &msg->body.heartbeat;
        if (length != HEARTBEAT_LENGTH) {
            return ZMP_UNPACK_MALFORMED;
        }
        h->time_us = zmp_get_u32(p);
        h->echo_seq = zmp_get_u16(p + 4);
        h->flags = p[6];
        return ZMP_UNPACK_OK;
    }
    case ZMP_MSG_ERROR: {
        zmp_error_report* e = &msg->body.error;
        if (length < ERROR_MIN_LENGTH || length > ERROR_MIN_LENGTH + ZMP_ERROR_TEXT_MAX) {
            return ZMP_UNPACK_MALFORMED;
        }
        e->code = p[0];
        e->detail = p[1];
        e->ref_seq = zmp_get_u16(p + 2);
        e->text_len = (uint8_t)(length - ERROR_MIN_LENGTH);
        memcpy(e->text, p + 4, e->text_len);
        return ZMP_UNPACK_OK;
    }
    case ZMP_MSG_SENSOR: {
        zmp_sensor_frame* s = &msg->body.sensor;
        uint16_t status;
        if (length != SENSOR_LENGTH && length != SENSOR_WITH_POSITIONS_LENGTH) {
            return ZMP_UNPACK_MALFORMED;
        }
        status = zmp_get_u16(p + 4);
        if (((status & ZMP_STATUS_SERVO_POSITIONS) != 0) !=
            (length == SENSOR_WITH_POSITIONS_LENGTH)) {
            return ZMP_UNPACK_MALFORMED;
        }
        s->time_us = zmp_get_u32(p);
        s->status = status;
        for (i = 0; i < ZMP_SENSOR_COUNT; ++i) {
            s->forces[i] = zmp_get_u16(p + 6 + 2 * i);
        }
        if ((status & ZMP_STATUS_SERVO_POSITIONS) != 0) {
            get_angles(payload + SENSOR_LENGTH, s->positions);
        } else {
            memset(s->positions, 0, sizeof s->positions);
        }
        return ZMP_UNPACK_OK;
    }
    case ZMP_MSG_JOINT_COMMAND:
        if (length != COMMAND_LENGTH) {
            return ZMP_UNPACK_MALFORMED;
        }
        msg->body.command.answers_seq = zmp_get_u16(p);
        get_angles(p + 2, msg->body.command.targets);
        return ZMP_UNPACK_OK;
    case ZMP_MSG_HOLD:
        if (length != HOLD_LENGTH || !valid_hold(p[0])) {
            return ZMP_UNPACK_MALFORMED;
        }
        msg->body.hold.mode = p[0];
        return ZMP_UNPACK_OK;
    default:
        return ZMP_UNPACK_UNKNOWN_TYPE;
    }
}
