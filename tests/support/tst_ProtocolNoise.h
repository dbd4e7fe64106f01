#pragma once
// A noisy line for the codec (docs/reliability.md): a stream of sensor frames, each byte
// corrupted independently with a given probability, decoded byte by byte as it is produced.
// Every frame accepted is compared, byte for byte, with what was sent under its sequence number:
// a difference is a corrupt frame accepted. Shared by the unit test and bench_decoder.

#include <zmp_wire.h>

#include <cstdint>
#include <cstring>
#include <random>

namespace zmp::link::test {

enum class ErrorModel {
    BitFlip,   ///< a corrupted byte has one random bit flipped
    RandomByte ///< a corrupted byte is replaced by a different random value
};

struct NoiseResult {
    std::uint64_t frames = 0;          ///< sensor frames sent
    std::uint64_t bytes = 0;           ///< bytes sent
    std::uint64_t byteErrors = 0;      ///< bytes corrupted
    std::uint64_t framesHit = 0;       ///< frames with at least one corrupted byte (delimiter too)
    std::uint64_t accepted = 0;        ///< frames the decoder delivered intact
    std::uint64_t acceptedCorrupt = 0; ///< frames the decoder delivered that were not sent so
    std::uint64_t lost = 0;            ///< frames sent and not delivered
    std::uint64_t intactLost = 0;      ///< of those, frames no error touched
    zmp_decoder_stats decoder{};
};

/// The sensor frame number `i`: every field a function of i.
inline zmp_message noiseFrame(std::uint64_t i) {
    zmp_message m;
    std::memset(&m, 0, sizeof m);
    m.type = ZMP_MSG_SENSOR;
    m.body.sensor.time_us = static_cast<std::uint32_t>(i * 10000u);
    m.body.sensor.status = ZMP_STATUS_SERVO_POSITIONS;
    std::uint64_t h = i * 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < ZMP_SENSOR_COUNT; ++k) {
        h ^= h >> 29;
        h *= 0xBF58476D1CE4E5B9ull;
        m.body.sensor.forces[k] = static_cast<std::uint16_t>(h >> 48);
    }
    for (int j = 0; j < ZMP_JOINT_COUNT; ++j) {
        h ^= h >> 31;
        h *= 0x94D049BB133111EBull;
        m.body.sensor.positions[j] = static_cast<std::int16_t>(static_cast<int>(h >> 52) - 2048);
    }
    return m;
}

inline NoiseResult runNoise(std::uint64_t frames, double byteErrorRate, ErrorModel model,
                            std::uint64_t seed) {
    NoiseResult r;
    std::mt19937_64 rng(seed);
    // The gap to the next corrupted byte is geometric: the same as a draw per byte, faster.
    std::geometric_distribution<std::uint64_t> gap(byteErrorRate);
    std::uniform_int_distribution<int> bit(0, 7);
    std::uniform_int_distribution<int> other(1, 255);
    std::uint64_t untilError = gap(rng);

    zmp_encoder encoder;
    zmp_encoder_init(&encoder, 0);
    zmp_decoder decoder;
    zmp_decoder_init(&decoder);

    // The last frames sent, by sequence number modulo the window: a frame is decoded at the
    // latest when the next one ends.
    constexpr std::size_t kWindow = 4;
    struct Sent {
        std::uint8_t payload[ZMP_MAX_PAYLOAD];
        std::size_t length;
        bool hit;
        bool delivered;
    } window[kWindow] = {};
    const auto retire = [&r](const Sent& s) {
        if (!s.delivered) {
            ++r.lost;
            r.intactLost += s.hit ? 0 : 1;
        }
    };

    for (std::uint64_t i = 0; i < frames; ++i) {
        zmp_message m = noiseFrame(i);
        std::uint8_t wire[ZMP_MAX_ENCODED];
        const std::size_t n = zmp_encoder_write(&encoder, &m, wire, sizeof wire);
        Sent& slot = window[m.seq % kWindow];
        if (i >= kWindow) {
            retire(slot);
        }
        slot.length = zmp_pack(&m, slot.payload);
        slot.hit = false;
        slot.delivered = false;
        for (std::size_t b = 0; b < n; ++b) {
            std::uint8_t byte = wire[b];
            if (untilError == 0) {
                byte = model == ErrorModel::BitFlip
                           ? static_cast<std::uint8_t>(byte ^ (1u << bit(rng)))
                           : static_cast<std::uint8_t>(byte ^ other(rng));
                ++r.byteErrors;
                slot.hit = true;
                untilError = gap(rng);
            } else {
                --untilError;
            }
            zmp_message got;
            if (zmp_decoder_feed(&decoder, byte, &got) == ZMP_DECODE_MESSAGE) {
                std::uint8_t payload[ZMP_MAX_PAYLOAD];
                const std::size_t length = zmp_pack(&got, payload);
                Sent& sent = window[got.seq % kWindow];
                if (!sent.delivered && length == sent.length &&
                    std::memcmp(payload, sent.payload, length) == 0) {
                    sent.delivered = true;
                    ++r.accepted;
                } else {
                    ++r.acceptedCorrupt;
                }
            }
        }
        r.framesHit += slot.hit ? 1 : 0;
        r.bytes += n;
    }
    // Flush: one clean delimiter ends whatever is pending, then the last frames are retired.
    zmp_message ignored;
    zmp_decoder_feed(&decoder, 0x00, &ignored);
    for (std::uint64_t i = frames > kWindow ? frames - kWindow : 0; i < frames; ++i) {
        retire(window[i % kWindow]);
    }
    r.frames = frames;
    r.decoder = decoder.stats;
    return r;
}

} // namespace zmp::link::test
