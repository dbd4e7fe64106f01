// libFuzzer target for the wire decoder (docs/reliability.md, "Fuzzing"); scripts/fuzz runs it.
// Any input is a byte stream from the line. Besides crashes and sanitizer reports, it checks:
// - every frame the C decoder accepts re-encodes and decodes to the same payload;
// - the C++ face accepts exactly the frames the C decoder accepts, and converts them back to
//   the same payload, reserved bits aside (angles survive the round trip through radians);
// - as a payload, the input either is refused by zmp_unpack or packs back to itself.
// A failed check aborts, which libFuzzer reports like a crash.
#include "link/Decoder.h"
#include "link/WireConversion.h"

#include <zmp_wire.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "fuzz_decoder: check failed: %s\n", what);
        std::abort();
    }
}

std::size_t packed(const zmp_message& m, std::uint8_t (&out)[ZMP_MAX_PAYLOAD]) {
    return zmp_pack(&m, out);
}

/// What the C++ face keeps of a message: reserved capability and heartbeat flag bits are
/// ignored on reception (docs/protocol.md), and an echo means nothing without the reply flag.
zmp_message canonical(zmp_message m) {
    if (m.type == ZMP_MSG_HELLO) {
        m.body.hello.capabilities &= ZMP_CAP_SERVO_POSITIONS;
    } else if (m.type == ZMP_MSG_HEARTBEAT) {
        m.body.heartbeat.flags &= ZMP_HEARTBEAT_REPLY;
        if ((m.body.heartbeat.flags & ZMP_HEARTBEAT_REPLY) == 0) {
            m.body.heartbeat.echo_seq = 0;
        }
    }
    return m;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    zmp_decoder decoder;
    zmp_decoder_init(&decoder);
    zmp::link::Decoder face;
    std::size_t accepted = 0;
    std::size_t rejected = 0; // tagged frames, which a decoder without a key does not deliver
    std::size_t faceAccepted = 0;
    for (std::size_t i = 0; i < size; ++i) {
        zmp_message m;
        const enum zmp_decode_result result = zmp_decoder_feed(&decoder, data[i], &m);
        rejected += result == ZMP_DECODE_REJECTED ? 1 : 0;
        const bool got = result == ZMP_DECODE_MESSAGE;
        const auto frame = face.push(data[i]);
        check(got == frame.has_value(), "the C++ face and the codec disagree");
        if (!got) {
            continue;
        }
        ++accepted;
        ++faceAccepted;
        std::uint8_t payload[ZMP_MAX_PAYLOAD];
        const std::size_t length = packed(m, payload);
        check(length > 0, "an accepted message does not pack");

        std::uint8_t wire[ZMP_MAX_ENCODED];
        const std::size_t n = zmp_encode(&m, wire, sizeof wire);
        check(n > 0, "an accepted message does not encode");
        zmp_decoder again;
        zmp_decoder_init(&again);
        zmp_message back;
        zmp_decoder_feed(&again, 0x00, &back);
        enum zmp_decode_result last = ZMP_DECODE_PENDING;
        for (std::size_t k = 0; k < n; ++k) {
            last = zmp_decoder_feed(&again, wire[k], &back);
        }
        check(last == ZMP_DECODE_MESSAGE, "a re-encoded message does not decode");
        std::uint8_t payload2[ZMP_MAX_PAYLOAD];
        check(packed(back, payload2) == length && std::memcmp(payload, payload2, length) == 0,
              "a message changed through encode and decode");

        const zmp_message fromFace = zmp::link::wire::toWire(frame->message, frame->seq);
        std::uint8_t payload3[ZMP_MAX_PAYLOAD];
        std::uint8_t payload4[ZMP_MAX_PAYLOAD];
        const std::size_t length4 = packed(canonical(m), payload4);
        check(packed(fromFace, payload3) == length4 &&
                  std::memcmp(payload3, payload4, length4) == 0,
              "a message changed through the C++ face");
    }
    const zmp_decoder_stats& s = decoder.stats;
    check(s.bytes == size, "bytes miscounted");
    check(accepted + rejected + s.malformed + s.unknown_types == s.frames, "frames miscounted");
    check(faceAccepted == accepted, "the C++ face lost frames");
    check(s.resyncs <= s.crc_failures + s.framing_errors, "more resyncs than rejections");

    if (size <= ZMP_MAX_PAYLOAD) {
        zmp_message m;
        if (zmp_unpack(data, size, &m) == ZMP_UNPACK_OK) {
            std::uint8_t payload[ZMP_MAX_PAYLOAD];
            if (m.type == ZMP_MSG_HELLO && size == ZMP_HELLO_V1_LENGTH) {
                // Version 1's shorter HELLO is read only to refuse it: never this version's.
                check(m.body.hello.version_major != ZMP_WIRE_VERSION_MAJOR,
                      "a short HELLO read as this version's");
            } else {
                check(packed(m, payload) == size && std::memcmp(payload, data, size) == 0,
                      "a payload does not pack back to itself");
            }
        }
    }
    return 0;
}
