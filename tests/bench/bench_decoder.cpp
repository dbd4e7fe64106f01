// Decoder throughput against the line it serves, and the codec's figures on a noisy line
// (docs/performance.md, docs/reliability.md). Run: scripts/bench bench_decoder.
//
// x_line_rate is the decoder's throughput divided by what a 115200 baud 8N1 line carries
// (11520 bytes/s), measured in the same run: the target is >= 100.
#include "link/Decoder.h"
#include "link/Encoder.h"
#include "tst_ProtocolNoise.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace zmp::link;

constexpr double kLineBytesPerS = 115200.0 / 10.0;

constexpr LinkKey kKey{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};

/// A clean stream of `frames` sensor frames with servo positions (45 bytes each on the wire,
/// 53 tagged when `auth` is keyed).
std::vector<std::uint8_t> sensorStream(std::uint64_t frames, zmp_auth* auth = nullptr) {
    std::vector<std::uint8_t> bytes;
    zmp_encoder encoder;
    zmp_encoder_init(&encoder, auth != nullptr ? 1 : 0); // keyed: after the HELLO's 0
    encoder.auth = auth;
    for (std::uint64_t i = 0; i < frames; ++i) {
        zmp_message m = test::noiseFrame(i);
        std::uint8_t wire[ZMP_MAX_ENCODED];
        const std::size_t n = zmp_encoder_write(&encoder, &m, wire, sizeof wire);
        bytes.insert(bytes.end(), wire, wire + n);
    }
    return bytes;
}

void reportRate(benchmark::State& state, std::size_t bytesPerIteration) {
    const auto total =
        static_cast<double>(bytesPerIteration) * static_cast<double>(state.iterations());
    state.SetBytesProcessed(static_cast<std::int64_t>(total));
    state.counters["x_line_rate"] =
        benchmark::Counter(total / kLineBytesPerS, benchmark::Counter::kIsRate);
}

// The C99 decoder alone, byte by byte, as a robot board or the simulator runs it.
void BM_DecodeC(benchmark::State& state) {
    const auto stream = sensorStream(10000);
    for (auto _ : state) {
        zmp_decoder d;
        zmp_decoder_init(&d);
        zmp_message m;
        std::uint64_t messages = 0;
        for (const std::uint8_t b : stream) {
            messages += zmp_decoder_feed(&d, b, &m) == ZMP_DECODE_MESSAGE ? 1 : 0;
        }
        benchmark::DoNotOptimize(messages);
    }
    reportRate(state, stream.size());
}
BENCHMARK(BM_DecodeC);

// The same stream tagged, through a keyed decoder: every frame's tag checked (SipHash-2-4 over
// 19 bytes of context and the 39-byte payload) and its counter.
void BM_DecodeKeyedC(benchmark::State& state) {
    const Nonce none{};
    zmp_auth robot;
    zmp_auth_init(&robot, ZMP_ROLE_ROBOT, kKey.data());
    zmp_auth_adopt(&robot, none.data(), none.data(), 0);
    const auto stream = sensorStream(10000, &robot);
    std::uint64_t messages = 0;
    for (auto _ : state) {
        zmp_auth console;
        zmp_auth_init(&console, ZMP_ROLE_CONSOLE, kKey.data());
        zmp_auth_adopt(&console, none.data(), none.data(), 0); // the stream starts at 1
        zmp_decoder d;
        zmp_decoder_init(&d);
        d.auth = &console;
        zmp_message m;
        messages = 0;
        for (const std::uint8_t b : stream) {
            messages += zmp_decoder_feed(&d, b, &m) == ZMP_DECODE_MESSAGE ? 1 : 0;
        }
        benchmark::DoNotOptimize(messages);
    }
    state.counters["accepted"] = static_cast<double>(messages);
    state.counters["frames_per_s"] = benchmark::Counter(
        10000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    reportRate(state, stream.size());
}
BENCHMARK(BM_DecodeKeyedC);

// One tag: SipHash-2-4 over the longest MAC input (19 bytes of context, a 39-byte sensor frame).
void BM_MacLongestFrame(benchmark::State& state) {
    std::uint8_t input[ZMP_MAC_CONTEXT_SIZE + ZMP_MAX_PAYLOAD] = {};
    for (auto _ : state) {
        benchmark::DoNotOptimize(input);
        benchmark::DoNotOptimize(zmp_siphash24(kKey.data(), input, sizeof input));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MacLongestFrame);

// The console's path: the C++ face, messages converted to SI units in a std::variant.
void BM_DecodeCxx(benchmark::State& state) {
    const auto stream = sensorStream(10000);
    for (auto _ : state) {
        Decoder d;
        double sum = 0;
        d.feed(stream, [&sum](const Frame& f) {
            sum += (*std::get<SensorFrame>(f.message).servoPositions)[0];
        });
        benchmark::DoNotOptimize(sum);
    }
    reportRate(state, stream.size());
}
BENCHMARK(BM_DecodeCxx);

void encodeCommands(benchmark::State& state, Encoder& e) {
    const JointCommand c{7, {0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7}};
    std::size_t bytes = 0;
    for (auto _ : state) {
        const EncodedFrame f = e.encode(c);
        bytes += f.size;
        benchmark::DoNotOptimize(f.data.data());
    }
    state.SetItemsProcessed(state.iterations());
    benchmark::DoNotOptimize(bytes);
}

// Encoding one joint command, as the console does every period.
void BM_EncodeCommand(benchmark::State& state) {
    Encoder e;
    encodeCommands(state, e);
}
BENCHMARK(BM_EncodeCommand);

// The same, keyed: the tag computed and appended.
void BM_EncodeCommandKeyed(benchmark::State& state) {
    Authenticator auth(Role::Console, kKey);
    auth.adopt(Nonce{}, Nonce{}, 0);
    Encoder e;
    e.attach(auth);
    encodeCommands(state, e);
}
BENCHMARK(BM_EncodeCommandKeyed);

// 10^6 sensor frames through a line with a byte error rate of 1e-3 (docs/reliability.md).
void noisyLine(benchmark::State& state, test::ErrorModel model) {
    test::NoiseResult r;
    for (auto _ : state) {
        r = test::runNoise(1000000, 1e-3, model, 2024);
    }
    const auto per = [&r](std::uint64_t n) {
        return static_cast<double>(n) / static_cast<double>(r.byteErrors);
    };
    state.counters["frames"] = static_cast<double>(r.frames);
    state.counters["byte_errors"] = static_cast<double>(r.byteErrors);
    state.counters["frames_hit"] = static_cast<double>(r.framesHit);
    state.counters["corrupt_accepted"] = static_cast<double>(r.acceptedCorrupt);
    state.counters["lost"] = static_cast<double>(r.lost);
    state.counters["intact_lost"] = static_cast<double>(r.intactLost);
    state.counters["lost_per_error"] = per(r.lost);
    state.counters["intact_lost_per_error"] = per(r.intactLost);
    state.counters["crc_failures"] = static_cast<double>(r.decoder.crc_failures);
    state.counters["framing_errors"] = static_cast<double>(r.decoder.framing_errors);
    state.counters["resyncs"] = static_cast<double>(r.decoder.resyncs);
}
void BM_NoisyLineBitFlips(benchmark::State& state) {
    noisyLine(state, test::ErrorModel::BitFlip);
}
void BM_NoisyLineRandomBytes(benchmark::State& state) {
    noisyLine(state, test::ErrorModel::RandomByte);
}
BENCHMARK(BM_NoisyLineBitFlips)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NoisyLineRandomBytes)->Iterations(1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
