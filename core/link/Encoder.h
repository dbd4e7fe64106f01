#pragma once
// Messages to bytes through the C99 codec: numbers the frames of one direction and writes the
// lead-in delimiter before the first (docs/protocol.md, "Framing").

#include "link/Authenticator.h"
#include "link/Messages.h"

#include <zmp_wire.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace zmp::link {

/// One frame ready for the wire, with no allocation.
struct EncodedFrame {
    std::array<std::uint8_t, ZMP_MAX_ENCODED> data{};
    std::size_t size = 0;
    std::uint16_t seq = 0; ///< the sequence number this frame carries

    [[nodiscard]] std::span<const std::uint8_t> bytes() const { return {data.data(), size}; }
};

class Encoder {
public:
    explicit Encoder(std::uint16_t firstSeq = 0);

    /// Throws std::invalid_argument when the wire cannot carry the message (an angle that is
    /// not finite or beyond +-kMaxWireAngleRad); the sequence then does not advance.
    EncodedFrame encode(const Message& message);
    /// The same, untagged even when keyed: only to refuse a peer of another major version,
    /// which cannot read a tag.
    EncodedFrame encodePlain(const Message& message);

    /// After a reconnection: the next frame gets a lead-in delimiter again; numbering goes on.
    void restart();
    /// Tags every frame (when keyed) and fills a HELLO's nonces from `auth`, which must outlive
    /// the encoder.
    void attach(Authenticator& auth) { state_.auth = auth.raw(); }

    [[nodiscard]] std::uint16_t nextSeq() const { return state_.next_seq; }

private:
    EncodedFrame encode(const Message& message, bool plain);
    zmp_encoder state_{};
};

} // namespace zmp::link
