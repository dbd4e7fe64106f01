#pragma once
// One side's authentication of the link (docs/protocol.md, "Authentication"): the C99
// authenticator (firmware/include/zmp_auth.h) that the side's Encoder tags with and its Decoder
// checks with, the session it is in, and the frames it rejected by reason. Without a key it is
// the bench's unauthenticated link: nothing tagged, tagged frames refused.

#include "link/Messages.h"

#include <zmp_auth.h>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace zmp::link {

/// The 128-bit key both ends of a link share (zmpctl key new writes one).
using LinkKey = std::array<std::uint8_t, ZMP_MAC_KEY_SIZE>;

/// Why an authenticated side dropped a CRC-valid frame.
enum class AuthRejection : std::uint8_t {
    BadMac = ZMP_AUTH_BAD_MAC,
    Replayed = ZMP_AUTH_REPLAYED,
    Stale = ZMP_AUTH_STALE,
    OtherSession = ZMP_AUTH_OTHER_SESSION,
    Untagged = ZMP_AUTH_UNTAGGED,
    NoKey = ZMP_AUTH_NO_KEY,
};

/// The reason's key in machine-readable output: bad_mac, replayed, stale, other_session,
/// untagged, no_key.
std::string_view key(AuthRejection reason);

/// Frames dropped, by reason (their meaning: zmp_auth_verdict in zmp_auth.h).
struct AuthStats {
    std::uint32_t badMac = 0;
    std::uint32_t replayed = 0;
    std::uint32_t stale = 0;
    std::uint32_t otherSession = 0;
    std::uint32_t untagged = 0;
    std::uint32_t noKey = 0;

    [[nodiscard]] std::uint32_t count(AuthRejection reason) const;
};

/// Every reason, in the order machine-readable output lists them.
inline constexpr std::array<AuthRejection, 6> kAuthRejections{
    AuthRejection::BadMac,       AuthRejection::Replayed, AuthRejection::Stale,
    AuthRejection::OtherSession, AuthRejection::Untagged, AuthRejection::NoKey};

/// Bytes from the operating system's random source (std::random_device: the CPU's generator
/// or /dev/urandom on Linux), for nonces and keys nobody can predict.
void fillRandom(std::span<std::uint8_t> out);
/// A nonce from fillRandom, for a session nobody can predict.
Nonce freshNonce();

class Authenticator {
public:
    /// `role`: this side. No key: an unauthenticated (bench) link.
    Authenticator(Role role, const std::optional<LinkKey>& key);
    Authenticator(const Authenticator&) = delete; // the encoder and decoder point into it
    Authenticator& operator=(const Authenticator&) = delete;

    [[nodiscard]] bool keyed() const { return state_.keyed != 0; }
    /// Both nonces known: a HELLO was accepted since the last begin().
    [[nodiscard]] bool established() const { return zmp_auth_established(&state_) != 0; }
    /// The console, before each HELLO: a fresh nonce, a new session.
    void begin(const Nonce& consoleNonce);
    /// On accepting the peer's HELLO (`peerHelloSeq`): the session of these nonces.
    void adopt(const Nonce& consoleNonce, const Nonce& robotNonce, std::uint16_t peerHelloSeq);
    /// The console nonce of the session (or of the HELLO awaiting its answer).
    [[nodiscard]] Nonce consoleNonce() const;

    [[nodiscard]] AuthStats stats() const;
    zmp_auth* raw() { return &state_; }

private:
    zmp_auth state_{};
};

/// The C authenticator's counters as the C++ side names them.
AuthStats toAuthStats(const zmp_auth_stats& stats);

} // namespace zmp::link
