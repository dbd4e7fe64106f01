#pragma once
// Bytes to messages through the C99 codec, one byte at a time, with the codec's counters of
// what was rejected and what went missing (docs/protocol.md, "Receiving").

#include "link/Authenticator.h"
#include "link/Messages.h"

#include <zmp_wire.h>

#include <concepts>
#include <cstdint>
#include <optional>
#include <span>

namespace zmp::link {

/// The decoder's counters (their meaning: zmp_decoder_stats in zmp_wire.h).
struct DecoderStats {
    std::uint32_t bytes = 0;
    std::uint32_t frames = 0;
    std::uint32_t crcFailures = 0;
    std::uint32_t framingErrors = 0;
    std::uint32_t malformed = 0;
    std::uint32_t unknownTypes = 0;
    std::uint32_t resyncs = 0;
    std::uint32_t bytesDiscarded = 0;
    std::uint32_t seqGaps = 0;
    std::uint32_t seqRewinds = 0;
};

/// The C codec's counters as the C++ side names them (every decoder, console's or robot's).
DecoderStats toDecoderStats(const zmp_decoder_stats& stats);

class Decoder {
public:
    Decoder();

    /// One byte in; a frame out when this byte completed a valid one.
    std::optional<Frame> push(std::uint8_t byte);

    /// Every byte in order; `onFrame(const Frame&)` for each valid frame.
    template <std::invocable<const Frame&> OnFrame>
    void feed(std::span<const std::uint8_t> bytes, OnFrame&& onFrame) {
        for (const std::uint8_t byte : bytes) {
            if (auto frame = push(byte)) {
                onFrame(*frame);
            }
        }
    }

    /// After a reconnection: hunt for the next delimiter without counting the partial frame
    /// as an error. Counters and the sequence expectation are kept.
    void resynchronise();
    /// Delivers only frames `auth` accepts (when keyed: authentic ones; it counts the others),
    /// which must outlive the decoder.
    void attach(Authenticator& auth) { state_.auth = auth.raw(); }

    [[nodiscard]] DecoderStats stats() const;
    /// Robot HELLOs whose tag failed (the authenticator counts them as bad_mac): before any
    /// session, the sign of a console holding another key than the robot's.
    [[nodiscard]] std::uint32_t robotHellosFailingTag() const { return robotHellosFailingTag_; }

private:
    zmp_decoder state_{};
    std::uint32_t robotHellosFailingTag_ = 0;
};

} // namespace zmp::link
