/* Frame encoding: payload, CRC-32C, COBS, delimiter (docs/protocol.md, "Framing"). */
#include "zmp_bytes.h"
#include "zmp_wire.h"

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

size_t zmp_encode(const zmp_message* msg, uint8_t* out, size_t capacity) {
    uint8_t frame[ZMP_MAX_FRAME];
    size_t length = zmp_pack(msg, frame);
    size_t encoded;
    if (length == 0 || capacity < length + ZMP_CRC_SIZE + 2) {
        return 0;
    }
    zmp_put_u32(frame + length, zmp_crc32c(frame, length));
    encoded = cobs_encode(frame, length + ZMP_CRC_SIZE, out);
    out[encoded] = 0x00;
    return encoded + 1;
}

void zmp_encoder_init(zmp_encoder* encoder, uint16_t first_seq) {
    encoder->next_seq = first_seq;
    encoder->started = 0;
}

size_t zmp_encoder_write(zmp_encoder* encoder, zmp_message* msg, uint8_t* out, size_t capacity) {
    /* Before the first frame, a lone delimiter ends whatever the line carried before. */
    size_t lead = encoder->started ? 0u : 1u;
    size_t written;
    if (capacity < lead) {
        return 0;
    }
    msg->seq = encoder->next_seq;
    written = zmp_encode(msg, out + lead, capacity - lead);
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
