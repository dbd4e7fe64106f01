#include "signal/Biquad.h"

#include <numbers>

namespace zmp::signal {

std::complex<double> Biquad::response(double frequencyHz, double sampleRateHz) const {
    const double w = 2 * std::numbers::pi * frequencyHz / sampleRateHz;
    const std::complex<double> z1 = std::polar(1.0, -w); // z⁻¹ on the unit circle
    const std::complex<double> z2 = z1 * z1;
    return (b0 + b1 * z1 + b2 * z2) / (1.0 + a1 * z1 + a2 * z2);
}

std::complex<double> response(std::span<const Biquad> sections, double frequencyHz,
                              double sampleRateHz) {
    std::complex<double> h = 1.0;
    for (const Biquad& s : sections) {
        h *= s.response(frequencyHz, sampleRateHz);
    }
    return h;
}

} // namespace zmp::signal
