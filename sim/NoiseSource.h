#pragma once
// Seeded random numbers for the sensor model. The engine (std::mt19937_64) is specified by the
// standard; the distributions are written here because the standard library's are not, so a
// seed gives the same run with any compiler.

#include <cstdint>
#include <random>

namespace zmp::sim {

class NoiseSource {
public:
    explicit NoiseSource(std::uint64_t seed);

    /// Uniform in [0, 1), 53 random bits.
    double uniform();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Normal with mean 0 and standard deviation 1 (Marsaglia's polar method).
    double normal();

private:
    std::mt19937_64 engine_;
    double spare_ = 0;
    bool hasSpare_ = false;
};

} // namespace zmp::sim
