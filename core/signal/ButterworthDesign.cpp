#include "signal/ButterworthDesign.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace zmp::signal {

std::vector<Biquad> designButterworthLowPass(int order, double cutoffHz, double sampleRateHz) {
    if (order < kMinButterworthOrder || order > kMaxButterworthOrder) {
        throw std::invalid_argument("Butterworth order " + std::to_string(order) +
                                    " is not supported (1 to 8)");
    }
    if (!(sampleRateHz > 0) || !std::isfinite(sampleRateHz)) {
        throw std::invalid_argument("the sample rate must be a positive number of hertz");
    }
    if (!(cutoffHz > 0) || !(cutoffHz < sampleRateHz / 2)) {
        throw std::invalid_argument("the cutoff must lie between 0 and half the sample rate (" +
                                    std::to_string(sampleRateHz / 2) + " Hz)");
    }
    // Pre-warping: the analogue prototype's cutoff Ωc = 2 fs tan(π fc / fs) maps onto fc. With
    // s' = s / Ωc, the bilinear transform is s' = (1/K)(1 − z⁻¹)/(1 + z⁻¹), K = tan(π fc / fs).
    const double k = std::tan(std::numbers::pi * cutoffHz / sampleRateHz);
    const double k2 = k * k;
    std::vector<Biquad> sections;
    sections.reserve(static_cast<std::size_t>((order + 1) / 2));
    // The normalised prototype's poles pair up as s'² + 2 sin(θ_m) s' + 1 with
    // θ_m = π (2m − 1) / (2n), m = 1 .. ⌊n/2⌋.
    for (int m = 1; m <= order / 2; ++m) {
        const double zeta2 = 2 * std::sin(std::numbers::pi * (2 * m - 1) / (2.0 * order)) * k;
        const double a0 = 1 + zeta2 + k2;
        sections.push_back(
            {k2 / a0, 2 * k2 / a0, k2 / a0, 2 * (k2 - 1) / a0, (1 - zeta2 + k2) / a0});
    }
    // An odd order keeps the real pole s' = −1: H = 1 / (s' + 1).
    if (order % 2 == 1) {
        sections.push_back({k / (1 + k), k / (1 + k), 0, (k - 1) / (k + 1), 0});
    }
    return sections;
}

} // namespace zmp::signal
