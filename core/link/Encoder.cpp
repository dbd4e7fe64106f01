#include "link/Encoder.h"

#include "link/WireConversion.h"

#include <stdexcept>

namespace zmp::link {

Encoder::Encoder(std::uint16_t firstSeq) {
    zmp_encoder_init(&state_, firstSeq);
}

EncodedFrame Encoder::encode(const Message& message) {
    return encode(message, false);
}

EncodedFrame Encoder::encodePlain(const Message& message) {
    return encode(message, true);
}

EncodedFrame Encoder::encode(const Message& message, bool plain) {
    zmp_message wireMessage = wire::toWire(message, state_.next_seq);
    EncodedFrame frame;
    frame.size =
        plain ? zmp_encoder_write_plain(&state_, &wireMessage, frame.data.data(), frame.data.size())
              : zmp_encoder_write(&state_, &wireMessage, frame.data.data(), frame.data.size());
    if (frame.size == 0) {
        // toWire only builds valid enumerations, so this is a broken invariant, not bad input.
        throw std::logic_error("Encoder: the codec refused a message built by toWire");
    }
    frame.seq = wireMessage.seq;
    return frame;
}

void Encoder::restart() {
    state_.started = 0;
}

} // namespace zmp::link
