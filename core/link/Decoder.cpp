#include "link/Decoder.h"

#include "link/WireConversion.h"

namespace zmp::link {

Decoder::Decoder() {
    zmp_decoder_init(&state_);
}

std::optional<Frame> Decoder::push(std::uint8_t byte) {
    zmp_message message;
    const enum zmp_decode_result result = zmp_decoder_feed(&state_, byte, &message);
    if (result == ZMP_DECODE_REJECTED) {
        // Rejected frames are unpacked before their tag is checked: the type is known.
        if (state_.verdict == ZMP_AUTH_BAD_MAC && message.type == ZMP_MSG_HELLO &&
            message.body.hello.role == ZMP_ROLE_ROBOT) {
            ++robotHellosFailingTag_;
        }
        return std::nullopt;
    }
    if (result != ZMP_DECODE_MESSAGE) {
        return std::nullopt;
    }
    return wire::fromWire(message);
}

void Decoder::resynchronise() {
    zmp_decoder_resync(&state_);
}

DecoderStats toDecoderStats(const zmp_decoder_stats& s) {
    return {s.bytes,         s.frames,  s.crc_failures,    s.framing_errors, s.malformed,
            s.unknown_types, s.resyncs, s.bytes_discarded, s.seq_gaps,       s.seq_rewinds};
}

DecoderStats Decoder::stats() const {
    return toDecoderStats(state_.stats);
}

} // namespace zmp::link
