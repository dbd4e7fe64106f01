#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace zmp::control {

/// SHA-256 (FIPS 180-4), to name a training data set in a model's sidecar by the hash of its
/// bytes, the same that `sha256sum FILE` prints.
class Sha256 {
public:
    Sha256();
    void update(std::string_view bytes);
    /// The digest as 64 lowercase hex digits; the object is spent afterwards.
    std::string hexDigest();

private:
    void compress(const std::uint8_t* block);

    std::array<std::uint32_t, 8> state_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t buffered_ = 0;
    std::uint64_t length_ = 0;
};

std::string sha256Hex(std::string_view bytes);

} // namespace zmp::control
