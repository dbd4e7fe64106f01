#pragma once
// A second-order section H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²); a first-order
// one has b2 = a2 = 0.

#include <complex>
#include <span>

namespace zmp::signal {

struct Biquad {
    double b0 = 1;
    double b1 = 0;
    double b2 = 0;
    double a1 = 0;
    double a2 = 0;

    /// H(e^{jωT}) at `frequencyHz` for a filter run at `sampleRateHz`.
    std::complex<double> response(double frequencyHz, double sampleRateHz) const;
};

/// The response of sections in cascade: the product of theirs.
std::complex<double> response(std::span<const Biquad> sections, double frequencyHz,
                              double sampleRateHz);

} // namespace zmp::signal
