#include "link/Authenticator.h"

#include <algorithm>
#include <random>

namespace zmp::link {

std::string_view key(AuthRejection reason) {
    switch (reason) {
    case AuthRejection::BadMac:
        return "bad_mac";
    case AuthRejection::Replayed:
        return "replayed";
    case AuthRejection::Stale:
        return "stale";
    case AuthRejection::OtherSession:
        return "other_session";
    case AuthRejection::Untagged:
        return "untagged";
    case AuthRejection::NoKey:
        return "no_key";
    }
    return "rejected";
}

std::uint32_t AuthStats::count(AuthRejection reason) const {
    switch (reason) {
    case AuthRejection::BadMac:
        return badMac;
    case AuthRejection::Replayed:
        return replayed;
    case AuthRejection::Stale:
        return stale;
    case AuthRejection::OtherSession:
        return otherSession;
    case AuthRejection::Untagged:
        return untagged;
    case AuthRejection::NoKey:
        return noKey;
    }
    return 0;
}

void fillRandom(std::span<std::uint8_t> out) {
    std::random_device source;
    for (std::size_t i = 0; i < out.size(); i += 4) {
        const std::uint32_t word = source();
        for (std::size_t b = 0; b < 4 && i + b < out.size(); ++b) {
            out[i + b] = static_cast<std::uint8_t>(word >> (8 * b));
        }
    }
}

Nonce freshNonce() {
    Nonce nonce{};
    fillRandom(nonce);
    return nonce;
}

Authenticator::Authenticator(Role role, const std::optional<LinkKey>& key) {
    zmp_auth_init(&state_, static_cast<std::uint8_t>(role), key ? key->data() : nullptr);
}

void Authenticator::begin(const Nonce& consoleNonce) {
    zmp_auth_begin(&state_, consoleNonce.data());
}

void Authenticator::adopt(const Nonce& consoleNonce, const Nonce& robotNonce,
                          std::uint16_t peerHelloSeq) {
    zmp_auth_adopt(&state_, consoleNonce.data(), robotNonce.data(), peerHelloSeq);
}

Nonce Authenticator::consoleNonce() const {
    Nonce n{};
    std::copy(std::begin(state_.current.console_nonce), std::end(state_.current.console_nonce),
              n.begin());
    return n;
}

AuthStats toAuthStats(const zmp_auth_stats& s) {
    return {s.bad_mac, s.replayed, s.stale, s.other_session, s.untagged, s.no_key};
}

AuthStats Authenticator::stats() const {
    return toAuthStats(state_.stats);
}

} // namespace zmp::link
