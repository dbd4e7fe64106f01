#pragma once
// A streaming Butterworth low-pass over several channels (the 8 force sensors, section V), one
// state per channel. Allocation-free once built.

#include "signal/Biquad.h"

#include <span>
#include <vector>

namespace zmp::signal {

class ButterworthLowPass {
public:
    /// Throws std::invalid_argument as designButterworthLowPass does, or for 0 channels.
    ButterworthLowPass(int order, double cutoffHz, double sampleRateHz, std::size_t channels);

    /// One sample of every channel: `out[c]` is channel c's next output. `in` and `out` have
    /// channels() elements and may be the same.
    void process(std::span<const double> in, std::span<double> out);
    /// One sample of one channel.
    double process(std::size_t channel, double x);

    /// Every channel back at rest (as if its input had always been 0).
    void reset();
    /// Every channel as if its input had always been `values[c]`: no start-up transient when the
    /// first sample is far from 0 (a loaded force sensor).
    void reset(std::span<const double> values);

    std::size_t channels() const { return channels_; }
    int order() const { return order_; }
    std::span<const Biquad> sections() const { return sections_; }

private:
    struct State {
        double z1 = 0;
        double z2 = 0;
    };

    int order_;
    std::size_t channels_;
    std::vector<Biquad> sections_;
    std::vector<State> state_; ///< channel-major: state_[channel · sections + section]
};

} // namespace zmp::signal
