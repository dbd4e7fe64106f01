/* Frame encoding: payload, CRC-32C, COBS, delimiter (docs/protocol.md, "Framing"). */
#include "zmp_auth.h"
#include "zmp_bytes.h"
#include "zmp_wire.h"

#include <string.h>

/* Consistent Overhead Byte Stuffing: removes every 0x00 from the frame so that 0x00 only ever
 * marks a frame's end, and the receiver regains alignment at the next 0x00 whatever it lost.
 * Frames are shorter than 254 bytes, so the overhead is exactly one byte. */
static size_t cobs_encode(const uint8_t* in, size_t length, uint8_t* out) {
    size_t code_at = 0;
    size_t o = 1;
    uint8_t code = 1;
    size_t i;
    for (i = 0; i < length; ++i) {
        if (in[i] == 0) {
            out[code_at] = code;
            code_at = o++;
            code = 1;
        } else {
            out[o++] = in[i];
            ++code;
        }
    }
    out[code_at] = code;
    return o;
}

/* Payload (and tag) in `frame`, `length` bytes: CRC, COBS, delimiter. */
static size_t finish(uint8_t* frame, size_t length, uint8_t* out, size_t capacity) {
    size_t encoded;
    if (capacity < length + ZMP_CRC_SIZE + 2) {
        return 0;
    }
    zmp_put_u32(frame + length, zmp_crc32c(frame, length));
    encoded = cobs_encode(frame, length + ZMP_CRC_SIZE, out);
    out[encoded] = 0x00;
    return encoded + 1;
}

size_t zmp_encode(const zmp_message* msg, uint8_t* out, size_t capacity) {
    uint8_t frame[ZMP_MAX_FRAME];
    const size_t length = zmp_pack(msg, frame);
    return length == 0 ? 0 : finish(frame, length, out, capacity);
}

/* A keyed encoder's frame: the type byte's tag bit, the tag after the payload (docs/protocol.md,
 * "Authentication"). The counter advances only for a frame that fits `capacity`. */
static size_t encode_tagged(zmp_auth* auth, const zmp_message* msg, uint8_t* out, size_t capacity) {
    uint8_t frame[ZMP_MAX_FRAME];
    const size_t length = zmp_pack(msg, frame);
    if (length == 0 || capacity < length + ZMP_TAG_SIZE + ZMP_CRC_SIZE + 2) {
        return 0;
    }
    frame[0] = (uint8_t)(frame[0] | ZMP_TYPE_TAGGED);
    zmp_auth_seal(auth, frame, length, frame + length);
    return finish(frame, length + ZMP_TAG_SIZE, out, capacity);
}

static void fill_nonces(const zmp_auth* auth, zmp_message* msg) {
    const int console = auth->role == ZMP_ROLE_CONSOLE;
    memcpy(msg->body.hello.nonce, console ? auth->current.console_nonce : auth->current.robot_nonce,
           ZMP_NONCE_SIZE);
    memcpy(msg->body.hello.peer_nonce,
           console ? auth->current.robot_nonce : auth->current.console_nonce, ZMP_NONCE_SIZE);
}

void zmp_encoder_init(zmp_encoder* encoder, uint16_t first_seq) {
    encoder->next_seq = first_seq;
    encoder->started = 0;
    encoder->auth = NULL;
}

static size_t write_frame(zmp_encoder* encoder, zmp_message* msg, uint8_t* out, size_t capacity,
                          int tagged) {
    /* Before the first frame, a lone delimiter ends whatever the line carried before. */
    size_t lead = encoder->started ? 0u : 1u;
    size_t written;
    if (capacity < lead) {
        return 0;
    }
    msg->seq = encoder->next_seq;
    if (encoder->auth != NULL && msg->type == ZMP_MSG_HELLO) {
        fill_nonces(encoder->auth, msg);
    }
    written = tagged ? encode_tagged(encoder->auth, msg, out + lead, capacity - lead)
                     : zmp_encode(msg, out + lead, capacity - lead);
    if (written == 0) {
        return 0;
    }
    if (lead) {
        out[0] = 0x00;
        encoder->started = 1;
    }
    encoder->next_seq = (uint16_t)(encoder->next_seq + 1u);
    return written + lead;
}

size_t zmp_encoder_write(zmp_encoder* encoder, zmp_message* msg, uint8_t* out, size_t capacity) {
    return write_frame(encoder, msg, out, capacity,
                       encoder->auth != NULL && encoder->auth->keyed != 0);
}

size_t zmp_encoder_write_plain(zmp_encoder* encoder, zmp_message* msg, uint8_t* out,
                               size_t capacity) {
    return write_frame(encoder, msg, out, capacity, 0);
}
