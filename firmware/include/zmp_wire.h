/*
 * zmp_wire: the ZMP Console wire protocol, robot and console side (docs/protocol.md).
 *
 * Portable C99, no dynamic allocation, no global state: every encoder and decoder is a small
 * struct the caller owns (sizes in docs/protocol.md, "Footprint"). The console and the simulator
 * compile this same code through core/link's thin C++ face: one wire format, one implementation.
 *
 * A frame on the wire is COBS(payload || CRC-32C(payload)) followed by a 0x00 delimiter.
 * The payload starts with the message type (1 byte) and the sender's sequence number
 * (2 bytes); every multi-byte field is little-endian.
 */
#ifndef ZMP_WIRE_H
#define ZMP_WIRE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ZMP_WIRE_VERSION_MAJOR 2
#define ZMP_WIRE_VERSION_MINOR 0

#define ZMP_SENSOR_COUNT 8 /* left foot sensors 0..3, then right foot sensors 0..3 */
#define ZMP_JOINT_COUNT 7  /* order: enum zmp_joint */
#define ZMP_ERROR_TEXT_MAX 32

#define ZMP_HEADER_SIZE 3  /* type, sequence */
#define ZMP_CRC_SIZE 4     /* CRC-32C, little-endian, after the payload */
#define ZMP_MAX_PAYLOAD 39 /* sensor frame with servo positions; error report with 32 chars */
#define ZMP_TAG_SIZE 8     /* the tag of an authenticated frame (zmp_auth.h), before the CRC */
#define ZMP_MAX_FRAME (ZMP_MAX_PAYLOAD + ZMP_TAG_SIZE + ZMP_CRC_SIZE)
#define ZMP_NONCE_SIZE 8 /* a HELLO's session nonce */
/* COBS adds one byte per started 254 bytes (frames are shorter), plus the delimiter, plus the
 * lead-in delimiter an encoder writes before its first frame. */
#define ZMP_MAX_ENCODED (1 + ZMP_MAX_FRAME + 1 + 1)
/* The payload of a HELLO of protocol version 1 (no nonces): read only to refuse it. */
#define ZMP_HELLO_V1_LENGTH 17

/* Angles on the wire: signed 16-bit in units of 1e-4 rad (range +-3.2767 rad). */
#define ZMP_ANGLE_UNITS_PER_RAD 10000

/* Message types. Direction: R->C robot to console, C->R console to robot. */
enum zmp_message_type {
    ZMP_MSG_HELLO = 0x01,         /* both ways: handshake */
    ZMP_MSG_HEARTBEAT = 0x02,     /* both ways: liveness and round trip */
    ZMP_MSG_ERROR = 0x03,         /* both ways: error report */
    ZMP_MSG_SENSOR = 0x10,        /* R->C: one sensor frame per control period */
    ZMP_MSG_JOINT_COMMAND = 0x20, /* C->R: 7 joint targets */
    ZMP_MSG_HOLD = 0x21           /* C->R: stop and hold, or release the hold */
};

/* The joint order the protocol fixes (sagittal joints of the left leg, of the right leg, then
 * the lateral pendulum). */
enum zmp_joint {
    ZMP_JOINT_LEFT_HIP = 0,
    ZMP_JOINT_LEFT_KNEE = 1,
    ZMP_JOINT_LEFT_ANKLE = 2,
    ZMP_JOINT_RIGHT_HIP = 3,
    ZMP_JOINT_RIGHT_KNEE = 4,
    ZMP_JOINT_RIGHT_ANKLE = 5,
    ZMP_JOINT_LATERAL_PENDULUM = 6
};

enum zmp_role { ZMP_ROLE_CONSOLE = 1, ZMP_ROLE_ROBOT = 2 };

/* zmp_hello.capabilities */
#define ZMP_CAP_SERVO_POSITIONS 0x01u /* the robot reports its servo positions */

/* zmp_sensor_frame.status */
#define ZMP_STATUS_FALLEN 0x0001u
#define ZMP_STATUS_SERVO_FAULT 0x0002u
#define ZMP_STATUS_SENSOR_FAULT 0x0004u
#define ZMP_STATUS_HOLD_ACTIVE 0x0008u
#define ZMP_STATUS_SERVO_POSITIONS 0x0010u /* the 7 positions follow the forces */
#define ZMP_STATUS_COMMAND_TIMEOUT 0x0020u /* the robot's own watchdog engaged the hold */

/* zmp_heartbeat.flags */
#define ZMP_HEARTBEAT_REPLY 0x01u /* echo_seq names the heartbeat this one answers */

/* zmp_hold.mode */
enum zmp_hold_mode { ZMP_HOLD_ENGAGE = 1, ZMP_HOLD_RELEASE = 2 };

/* zmp_error_report.code */
enum zmp_error_code {
    ZMP_ERR_VERSION_MISMATCH = 1, /* detail: the receiver's major version */
    ZMP_ERR_COUNT_MISMATCH = 2,   /* detail: 0 sensors, 1 joints */
    ZMP_ERR_NOT_READY = 3,        /* a command before the handshake */
    ZMP_ERR_UNKNOWN_TYPE = 4,     /* detail: the type received */
    ZMP_ERR_MALFORMED = 5,        /* detail: the type received */
    ZMP_ERR_OUT_OF_RANGE = 6,     /* detail: the joint index */
    ZMP_ERR_SERVO_FAULT = 7,      /* detail: the joint index */
    ZMP_ERR_SENSOR_FAULT = 8,     /* detail: the sensor index */
    ZMP_ERR_KEY_MISMATCH = 9,     /* detail: 0 the sender needs a key, 1 the sender has none */
    ZMP_ERR_OTHER = 255
};

typedef struct zmp_hello {
    uint8_t version_major;
    uint8_t version_minor;
    uint8_t role; /* enum zmp_role */
    uint8_t sensor_count;
    uint8_t joint_count;
    uint8_t capabilities; /* ZMP_CAP_* */
    uint32_t robot_id;    /* robot: its identity; console: the one it expects, 0 for any */
    uint32_t period_us;   /* robot: its sensor frame period; console: the one it asks, 0 default */
    uint8_t nonce[ZMP_NONCE_SIZE];      /* the sender's session nonce (zeros: unkeyed) */
    uint8_t peer_nonce[ZMP_NONCE_SIZE]; /* robot: the console nonce it answers */
} zmp_hello;

typedef struct zmp_heartbeat {
    uint32_t time_us;  /* the sender's clock */
    uint16_t echo_seq; /* with ZMP_HEARTBEAT_REPLY: the sequence of the heartbeat answered */
    uint8_t flags;     /* ZMP_HEARTBEAT_* */
} zmp_heartbeat;

typedef struct zmp_sensor_frame {
    uint32_t time_us; /* the robot's clock when the forces were sampled; wraps after 2^32 us */
    uint16_t status;  /* ZMP_STATUS_* */
    uint16_t forces[ZMP_SENSOR_COUNT];  /* raw ADC counts */
    int16_t positions[ZMP_JOINT_COUNT]; /* 1e-4 rad; on the wire iff ZMP_STATUS_SERVO_POSITIONS */
} zmp_sensor_frame;

typedef struct zmp_joint_command {
    uint16_t answers_seq;             /* sequence of the sensor frame this command answers */
    int16_t targets[ZMP_JOINT_COUNT]; /* 1e-4 rad */
} zmp_joint_command;

typedef struct zmp_hold {
    uint8_t mode; /* enum zmp_hold_mode */
} zmp_hold;

typedef struct zmp_error_report {
    uint8_t code;                  /* enum zmp_error_code */
    uint8_t detail;                /* meaning per code */
    uint16_t ref_seq;              /* sequence of the frame that caused it, 0 if none */
    uint8_t text_len;              /* 0..ZMP_ERROR_TEXT_MAX */
    char text[ZMP_ERROR_TEXT_MAX]; /* ASCII, not NUL-terminated on the wire */
} zmp_error_report;

typedef struct zmp_message {
    uint8_t type;   /* enum zmp_message_type */
    uint16_t seq;   /* the sender's sequence number */
    uint8_t tagged; /* decoded: the frame carried a tag (verified, when the receiver is keyed) */
    union {
        zmp_hello hello;
        zmp_heartbeat heartbeat;
        zmp_sensor_frame sensor;
        zmp_joint_command command;
        zmp_hold hold;
        zmp_error_report error;
    } body;
} zmp_message;

/* ---- CRC-32C (Castagnoli, reflected, init and final XOR 0xFFFFFFFF) ---- */
uint32_t zmp_crc32c(const uint8_t* data, size_t length);

/* ---- payloads ---- */

/* Writes the payload of `msg` (header and fields, no CRC) into `payload`; returns its length,
 * or 0 when the message cannot be sent as it is (unknown type, bad enumeration, text too long). */
size_t zmp_pack(const zmp_message* msg, uint8_t payload[ZMP_MAX_PAYLOAD]);

enum zmp_unpack_result {
    ZMP_UNPACK_OK = 0,
    ZMP_UNPACK_UNKNOWN_TYPE = 1, /* a type this version does not know (a later minor's) */
    ZMP_UNPACK_MALFORMED = 2     /* a known type with the wrong length or a bad field */
};
/* Reads a payload (header and fields, no CRC) into `msg`. */
enum zmp_unpack_result zmp_unpack(const uint8_t* payload, size_t length, zmp_message* msg);

/* ---- encoding ---- */

/* Writes the whole frame for `msg` (COBS, CRC, delimiter; no lead-in) into `out`; returns the
 * bytes written, or 0 when `msg` is invalid or `capacity` too small (ZMP_MAX_ENCODED suffices). */
size_t zmp_encode(const zmp_message* msg, uint8_t* out, size_t capacity);

/* An encoder numbers its frames and writes the lead-in delimiter before its first frame. */
struct zmp_auth;

/* An encoder numbers its frames and writes the lead-in delimiter before its first frame; with
 * `auth` (NULL after init) keyed, it tags every frame and fills a HELLO's nonces. */
typedef struct zmp_encoder {
    uint16_t next_seq;
    uint8_t started;
    struct zmp_auth* auth;
} zmp_encoder;

void zmp_encoder_init(zmp_encoder* encoder, uint16_t first_seq);
/* Stamps msg->seq with the next sequence number and encodes it; returns as zmp_encode. The
 * sequence advances only when a frame was written. */
size_t zmp_encoder_write(zmp_encoder* encoder, zmp_message* msg, uint8_t* out, size_t capacity);
/* The same without a tag, even when keyed: only for refusing a peer of another major version,
 * which cannot read a tag. */
size_t zmp_encoder_write_plain(zmp_encoder* encoder, zmp_message* msg, uint8_t* out,
                               size_t capacity);

/* ---- decoding, one byte at a time ---- */

/* Counters wrap modulo 2^32. */
typedef struct zmp_decoder_stats {
    uint32_t bytes;           /* bytes fed */
    uint32_t frames;          /* frames with a good CRC (messages, unknown types, malformed) */
    uint32_t crc_failures;    /* well-framed, CRC wrong */
    uint32_t framing_errors;  /* COBS broken, too short, too long */
    uint32_t malformed;       /* good CRC, known type, wrong length or field */
    uint32_t unknown_types;   /* good CRC, type unknown to this version: ignored */
    uint32_t resyncs;         /* episodes of lost alignment: a rejection after a good frame */
    uint32_t bytes_discarded; /* bytes of rejected frames, and before the first delimiter */
    uint32_t seq_gaps;        /* frames missing, from the peer's sequence numbers */
    uint32_t seq_rewinds;     /* a sequence number going back (peer restarted, duplicate) */
} zmp_decoder_stats;

enum zmp_decode_result {
    ZMP_DECODE_PENDING = 0,       /* no frame ended with this byte */
    ZMP_DECODE_MESSAGE = 1,       /* *msg holds a message */
    ZMP_DECODE_CRC_FAILURE = 2,   /* a frame was rejected */
    ZMP_DECODE_FRAMING_ERROR = 3, /* a frame was rejected */
    ZMP_DECODE_MALFORMED = 4,     /* a frame with a good CRC was rejected */
    ZMP_DECODE_UNKNOWN_TYPE = 5,  /* a frame of an unknown type was ignored */
    ZMP_DECODE_REJECTED = 6       /* CRC-valid, not authentic: zmp_decoder.verdict says why */
};

typedef struct zmp_decoder {
    uint8_t buffer[ZMP_MAX_FRAME];
    uint8_t length;      /* decoded bytes in buffer */
    uint8_t block_left;  /* data bytes left in the current COBS block */
    uint8_t block_code;  /* the current block's code byte, 0 before the first */
    uint8_t flags;       /* internal state bits */
    uint32_t raw_length; /* encoded bytes of the current frame */
    uint16_t expected_seq;
    uint8_t verdict;       /* enum zmp_auth_verdict of the last ZMP_DECODE_REJECTED */
    struct zmp_auth* auth; /* NULL after init: no authentication (as an unkeyed side) */
    zmp_decoder_stats stats;
} zmp_decoder;

/* Starts hunting: bytes before the first 0x00 are discarded without counting an error. */
void zmp_decoder_init(zmp_decoder* decoder);
/* Feeds one byte; when it ends a frame, returns what became of it (and fills *msg on
 * ZMP_DECODE_MESSAGE). A HELLO re-bases the sequence without counting a gap. With `auth`, a
 * frame is delivered only when zmp_auth_open() accepts it, and only delivered frames count in
 * the sequence counters. */
enum zmp_decode_result zmp_decoder_feed(zmp_decoder* decoder, uint8_t byte, zmp_message* msg);
/* After the line was reopened: drop the partial frame (as discarded bytes, not as an error) and
 * hunt for the next delimiter. Counters and the sequence expectation are kept. */
void zmp_decoder_resync(zmp_decoder* decoder);

#ifdef __cplusplus
}
#endif

#endif /* ZMP_WIRE_H */
