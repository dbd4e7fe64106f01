#pragma once
// Digital Butterworth low-pass filters by the bilinear transform with pre-warping, so that the
// digital filter's −3 dB point falls exactly on the asked cutoff.

#include "signal/Biquad.h"

#include <vector>

namespace zmp::signal {

/// The orders designButterworthLowPass accepts.
inline constexpr int kMinButterworthOrder = 1;
inline constexpr int kMaxButterworthOrder = 8;

/// The sections (⌈order/2⌉ of them, the first-order one last) of an order-`order` Butterworth
/// low-pass with cutoff `cutoffHz` at `sampleRateHz`. Its response is
/// |H|² = 1 / (1 + (tan(πf/fs) / tan(πfc/fs))^(2·order)): unit gain at DC, −3.01 dB at fc.
/// Throws std::invalid_argument unless 1 ≤ order ≤ 8 and 0 < cutoffHz < sampleRateHz / 2.
std::vector<Biquad> designButterworthLowPass(int order, double cutoffHz, double sampleRateHz);

} // namespace zmp::signal
