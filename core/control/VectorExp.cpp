// A vectorised exp: Cody-Waite range reduction x = n ln2 + r (|r| <= ln2/2), the Taylor series
// of exp(r) to degree 13 evaluated by Estrin's scheme (short dependency chains, so the vector
// units stay busy), and 2^n built directly in the exponent bits. Written once with GCC/Clang
// vector types and instantiated per instruction set; nothing here touches Eigen, so compiling
// one function for a wider instruction set cannot leak wider code into other translation units.
#include "control/VectorExp.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace zmp::control {

namespace {

constexpr double kLog2e = 1.4426950408889634074;
// ln 2 split so that n * kLn2Hi is exact for |n| < 2^11 (fdlibm's constants).
constexpr double kLn2Hi = 6.93147180369123816490e-01;
constexpr double kLn2Lo = 1.90821492927058770002e-10;
// 1.5 * 2^52: adding it rounds to the nearest integer and leaves that integer in the low bits.
constexpr double kShifter = 6755399441055744.0;
constexpr double kLowest = -708.0; // 2^n stays a normal number
constexpr double kHighest = 709.0; // and finite
constexpr std::uint64_t kOneBits = 0x3ff0000000000000ULL;

template <int Lanes> struct Vec {
    using D __attribute__((vector_size(Lanes * sizeof(double)))) = double;
    using U __attribute__((vector_size(Lanes * sizeof(double)))) = std::uint64_t;
};

// Replaces values[0..Lanes) by their exp. Pointers rather than vectors as arguments: passing
// wide vectors by value between functions would depend on the caller's instruction set.
// Returns true when a lane was outside [kLowest, kHighest] or NaN (its result is then garbage).
template <int Lanes> __attribute__((always_inline)) inline bool expPacket(double* values) {
    using D = typename Vec<Lanes>::D;
    using U = typename Vec<Lanes>::U;
    D x;
    std::memcpy(&x, values, sizeof x);
    const D shifted = x * kLog2e + kShifter;
    const D n = shifted - kShifter;
    const D r = (x - n * kLn2Hi) - n * kLn2Lo;
    // exp(r) = sum r^k / k!, k = 0..13: the first omitted term is below 3e-18 for |r| <= ln2/2.
    const D r2 = r * r;
    const D r4 = r2 * r2;
    const D r8 = r4 * r4;
    const D a0 = 1.0 + r;
    const D a1 = 1.0 / 2 + r * (1.0 / 6);
    const D a2 = 1.0 / 24 + r * (1.0 / 120);
    const D a3 = 1.0 / 720 + r * (1.0 / 5040);
    const D a4 = 1.0 / 40320 + r * (1.0 / 362880);
    const D a5 = 1.0 / 3628800 + r * (1.0 / 39916800);
    const D a6 = 1.0 / 479001600 + r * (1.0 / 6227020800);
    const D b0 = a0 + r2 * a1;
    const D b1 = a2 + r2 * a3;
    const D b2 = a4 + r2 * a5;
    const D c0 = b0 + r4 * b1;
    const D c1 = b2 + r4 * a6;
    const D poly = c0 + r8 * c1;
    // 2^n: n sits in the low bits of `shifted`; move it into the exponent field.
    U bits;
    std::memcpy(&bits, &shifted, sizeof bits);
    bits = (bits << 52) + kOneBits;
    D scale;
    std::memcpy(&scale, &bits, sizeof scale);
    const D result = poly * scale;
    std::memcpy(values, &result, sizeof result);
    const auto outside = (x < kLowest) | (x > kHighest) | (x != x);
    long any = 0;
    for (int lane = 0; lane < Lanes; ++lane) {
        any |= outside[lane];
    }
    return any != 0;
}

template <int Lanes>
__attribute__((always_inline)) inline void expSpan(double* values, std::size_t count) {
    std::size_t i = 0;
    double saved[Lanes];
    for (; i + Lanes <= count; i += Lanes) {
        std::memcpy(saved, values + i, sizeof saved);
        if (expPacket<Lanes>(values + i)) {
            // Out of range or NaN: let the C library decide (denormals, 0, inf, NaN).
            for (int lane = 0; lane < Lanes; ++lane) {
                values[i + lane] = std::exp(saved[lane]);
            }
        }
    }
    for (; i < count; ++i) {
        values[i] = std::exp(values[i]);
    }
}

void expBaseline(double* values, std::size_t count) {
    expSpan<2>(values, count);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ZMP_EXP_X86_VARIANTS 1
__attribute__((target("arch=x86-64-v3"))) void expV3(double* values, std::size_t count) {
    expSpan<4>(values, count);
}
__attribute__((target("arch=x86-64-v4"))) void expV4(double* values, std::size_t count) {
    expSpan<8>(values, count);
}
#endif

bool supported(ExpIsa isa) {
    switch (isa) {
    case ExpIsa::Baseline:
        return true;
#ifdef ZMP_EXP_X86_VARIANTS
    case ExpIsa::X86_64_V3:
        return __builtin_cpu_supports("x86-64-v3");
    case ExpIsa::X86_64_V4:
        return __builtin_cpu_supports("x86-64-v4");
#else
    case ExpIsa::X86_64_V3:
    case ExpIsa::X86_64_V4:
        return false;
#endif
    }
    return false;
}

using ExpFunction = void (*)(double*, std::size_t);

ExpFunction function(ExpIsa isa) {
    switch (isa) {
#ifdef ZMP_EXP_X86_VARIANTS
    case ExpIsa::X86_64_V3:
        return &expV3;
    case ExpIsa::X86_64_V4:
        return &expV4;
#endif
    default:
        return &expBaseline;
    }
}

} // namespace

std::string_view toString(ExpIsa isa) {
    switch (isa) {
    case ExpIsa::Baseline:
        return "x86-64 baseline";
    case ExpIsa::X86_64_V3:
        return "x86-64-v3 (AVX2)";
    case ExpIsa::X86_64_V4:
        return "x86-64-v4 (AVX-512)";
    }
    return "?";
}

std::vector<ExpIsa> supportedExpIsas() {
    std::vector<ExpIsa> isas;
    for (const ExpIsa isa : {ExpIsa::Baseline, ExpIsa::X86_64_V3, ExpIsa::X86_64_V4}) {
        if (supported(isa)) {
            isas.push_back(isa);
        }
    }
    return isas;
}

ExpIsa bestExpIsa() {
    static const ExpIsa best = supportedExpIsas().back();
    return best;
}

void expInPlace(std::span<double> values) {
    static const ExpFunction best = function(bestExpIsa());
    best(values.data(), values.size());
}

void expInPlace(std::span<double> values, ExpIsa isa) {
    if (!supported(isa)) {
        throw std::invalid_argument("expInPlace: this processor cannot run " +
                                    std::string(toString(isa)));
    }
    function(isa)(values.data(), values.size());
}

} // namespace zmp::control
