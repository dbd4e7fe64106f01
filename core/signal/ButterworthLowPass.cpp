#include "signal/ButterworthLowPass.h"

#include "signal/ButterworthDesign.h"

#include <algorithm>
#include <stdexcept>

namespace zmp::signal {

ButterworthLowPass::ButterworthLowPass(int order, double cutoffHz, double sampleRateHz,
                                       std::size_t channels)
    : order_(order)
    , channels_(channels)
    , sections_(designButterworthLowPass(order, cutoffHz, sampleRateHz)) {
    if (channels == 0) {
        throw std::invalid_argument("a filter needs at least one channel");
    }
    state_.resize(channels_ * sections_.size());
}

double ButterworthLowPass::process(std::size_t channel, double x) {
    State* state = state_.data() + channel * sections_.size();
    for (const Biquad& s : sections_) {
        // Direct form II transposed: two state values per section, good numerical behaviour.
        State& z = *state++;
        const double y = s.b0 * x + z.z1;
        z.z1 = s.b1 * x - s.a1 * y + z.z2;
        z.z2 = s.b2 * x - s.a2 * y;
        x = y;
    }
    return x;
}

void ButterworthLowPass::process(std::span<const double> in, std::span<double> out) {
    for (std::size_t c = 0; c < channels_; ++c) {
        out[c] = process(c, in[c]);
    }
}

void ButterworthLowPass::reset() {
    std::fill(state_.begin(), state_.end(), State{});
}

void ButterworthLowPass::reset(std::span<const double> values) {
    // In steady state x = y = v through each section (unit DC gain): from y = b0 x + z1 and
    // z2 = b2 x − a2 y follow z1 = (1 − b0) v and z2 = (b2 − a2) v.
    for (std::size_t c = 0; c < channels_; ++c) {
        const double v = values[c];
        State* state = state_.data() + c * sections_.size();
        for (const Biquad& s : sections_) {
            *state++ = {(1 - s.b0) * v, (s.b2 - s.a2) * v};
        }
    }
}

} // namespace zmp::signal
