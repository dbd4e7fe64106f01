/* Byte-at-a-time decoding (docs/protocol.md, "Receiving"): COBS is undone as the bytes arrive,
 * so a frame is complete, checked and unpacked on its delimiter, with no second pass and no
 * buffer beyond one frame. Every 0x00 realigns the decoder: a corrupt frame costs itself, and
 * the next one only when the corruption destroyed the delimiter between them. */
#include "zmp_auth.h"
#include "zmp_bytes.h"
#include "zmp_wire.h"

#include <string.h>

enum {
    HUNTING = 0x01,    /* before the first delimiter: bytes are dropped, no error counted */
    OVERFLOW = 0x02,   /* the current frame outgrew the buffer: dropped at its delimiter */
    HAVE_SEQ = 0x04,   /* expected_seq is meaningful */
    BAD_EPISODE = 0x08 /* the last frame was rejected: the next rejection is the same resync */
};

void zmp_decoder_init(zmp_decoder* decoder) {
    memset(decoder, 0, sizeof *decoder);
    decoder->flags = HUNTING;
}

void zmp_decoder_resync(zmp_decoder* decoder) {
    decoder->flags |= HUNTING;
}

static void start_frame(zmp_decoder* d) {
    d->length = 0;
    d->block_left = 0;
    d->block_code = 0;
    d->raw_length = 0;
    d->flags &= (uint8_t) ~(HUNTING | OVERFLOW);
}

static enum zmp_decode_result reject(zmp_decoder* d, enum zmp_decode_result why) {
    d->stats.bytes_discarded += d->raw_length;
    if ((d->flags & BAD_EPISODE) == 0) {
        ++d->stats.resyncs;
        d->flags |= BAD_EPISODE;
    }
    if (why == ZMP_DECODE_CRC_FAILURE) {
        ++d->stats.crc_failures;
    } else {
        ++d->stats.framing_errors;
    }
    return why;
}

/* Gaps are counted modulo 2^16: a jump forward of less than half the range is frames lost,
 * anything else a rewind (the peer restarted or repeated itself). */
static void track_sequence(zmp_decoder* d, uint8_t type, uint16_t seq) {
    if ((d->flags & HAVE_SEQ) != 0 && type != ZMP_MSG_HELLO) {
        uint16_t jump = (uint16_t)(seq - d->expected_seq);
        if (jump != 0 && jump < 0x8000u) {
            d->stats.seq_gaps += jump;
        } else if (jump != 0) {
            ++d->stats.seq_rewinds;
        }
    }
    d->expected_seq = (uint16_t)(seq + 1u);
    d->flags |= HAVE_SEQ;
}

static enum zmp_decode_result end_frame(zmp_decoder* d, zmp_message* msg) {
    size_t payload;
    uint8_t type;
    const uint8_t* tag = NULL;
    enum zmp_unpack_result unpacked;
    enum zmp_auth_verdict verdict = ZMP_AUTH_OK;
    int keyed;
    if (d->raw_length == 0) {
        return ZMP_DECODE_PENDING; /* back-to-back delimiters: nothing lost */
    }
    if ((d->flags & HUNTING) != 0) {
        d->stats.bytes_discarded += d->raw_length;
        return ZMP_DECODE_PENDING;
    }
    if ((d->flags & OVERFLOW) != 0 || d->block_left != 0 ||
        d->length < ZMP_HEADER_SIZE + ZMP_CRC_SIZE) {
        return reject(d, ZMP_DECODE_FRAMING_ERROR);
    }
    payload = (size_t)d->length - ZMP_CRC_SIZE;
    if (zmp_crc32c(d->buffer, payload) != zmp_get_u32(d->buffer + payload)) {
        return reject(d, ZMP_DECODE_CRC_FAILURE);
    }
    d->flags &= (uint8_t)~BAD_EPISODE;
    ++d->stats.frames;
    /* A tagged frame: the tag follows the payload, the type byte carries the tag bit (covered
     * by the tag, so it cannot be cleared on the way without failing it). */
    type = d->buffer[0];
    keyed = d->auth != NULL && d->auth->keyed != 0;
    if (!keyed) {
        /* Unkeyed, the counters see every CRC-valid frame; keyed, only authentic ones. */
        track_sequence(d, (uint8_t)(type & ~ZMP_TYPE_TAGGED), zmp_get_u16(d->buffer + 1));
    }
    if ((type & ZMP_TYPE_TAGGED) != 0) {
        if (payload < ZMP_HEADER_SIZE + ZMP_TAG_SIZE) {
            ++d->stats.malformed;
            return ZMP_DECODE_MALFORMED;
        }
        payload -= ZMP_TAG_SIZE;
        tag = d->buffer + payload;
        d->buffer[0] = (uint8_t)(type & ~ZMP_TYPE_TAGGED);
    }
    unpacked = zmp_unpack(d->buffer, payload, msg);
    d->buffer[0] = type;
    if (unpacked == ZMP_UNPACK_UNKNOWN_TYPE) {
        ++d->stats.unknown_types;
        return ZMP_DECODE_UNKNOWN_TYPE;
    }
    if (unpacked == ZMP_UNPACK_MALFORMED) {
        ++d->stats.malformed;
        return ZMP_DECODE_MALFORMED;
    }
    msg->tagged = tag != NULL;
    if (d->auth != NULL) {
        verdict = zmp_auth_open(d->auth, d->buffer, payload, tag, msg);
    } else if (tag != NULL && msg->type != ZMP_MSG_HELLO) {
        verdict = ZMP_AUTH_NO_KEY; /* no authenticator to count it: the result says why */
    }
    if (verdict != ZMP_AUTH_OK) {
        d->verdict = (uint8_t)verdict;
        return ZMP_DECODE_REJECTED;
    }
    if (keyed) {
        track_sequence(d, msg->type, msg->seq);
    }
    return ZMP_DECODE_MESSAGE;
}

static void append(zmp_decoder* d, uint8_t byte) {
    if (d->length == ZMP_MAX_FRAME) {
        d->flags |= OVERFLOW;
        return;
    }
    d->buffer[d->length++] = byte;
}

enum zmp_decode_result zmp_decoder_feed(zmp_decoder* d, uint8_t byte, zmp_message* msg) {
    enum zmp_decode_result result;
    ++d->stats.bytes;
    if (byte == 0x00) {
        result = end_frame(d, msg);
        start_frame(d);
        return result;
    }
    ++d->raw_length;
    if ((d->flags & (HUNTING | OVERFLOW)) != 0) {
        return ZMP_DECODE_PENDING;
    }
    if (d->block_left == 0) {
        /* A code byte: the previous block (unless it was a full 254-byte one) ended with a
         * zero that COBS removed; the last block's zero is the delimiter's and is not added. */
        if (d->block_code != 0 && d->block_code != 0xFFu) {
            append(d, 0x00);
        }
        d->block_code = byte;
        d->block_left = (uint8_t)(byte - 1u);
    } else {
        append(d, byte);
        --d->block_left;
    }
    return ZMP_DECODE_PENDING;
}
