// The exp: Cody-Waite range reduction x = n ln2 + r (|r| <= ln2/2), the Taylor series of exp(r)
// to degree 12 evaluated by Estrin's scheme (short dependency chains keep the vector units
// busy), and 2^n built directly in the exponent bits. Each kernel is written once for a vector
// of Lanes doubles and instantiated per instruction set.
#include "control/SimdKernels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace zmp::control {

namespace {

constexpr double kLog2e = 1.4426950408889634074;
// ln 2 split so that n * kLn2Hi is exact for |n| < 2^11 (fdlibm's constants).
constexpr double kLn2Hi = 6.93147180369123816490e-01;
constexpr double kLn2Lo = 1.90821492927058770002e-10;
// 1.5 * 2^52: adding it rounds to the nearest integer and leaves that integer in the low bits.
constexpr double kShifter = 6755399441055744.0;
// Inside [kLowest, kHighest] n stays in [-1022, 1023]; outside it the C library is asked.
constexpr double kLowest = -708.0;
constexpr double kHighest = 709.0;
constexpr std::uint64_t kOneBits = 0x3ff0000000000000ULL;
constexpr std::uint64_t kShifterBits = 0x4338000000000000ULL; // the bits of kShifter

template <int Lanes> struct Vec {
    using D __attribute__((vector_size(Lanes * sizeof(double)))) = double;
    using U __attribute__((vector_size(Lanes * sizeof(double)))) = std::uint64_t;
};

// What the caller knows of the arguments. Any: nothing; NotPositive: x <= 0 (only the
// underflow to flag); Unchecked: every x is in [-708, 0] (nothing to flag).
enum class Arguments { Any, NotPositive, Unchecked };

// y[0..Lanes) = exp(x[0..Lanes)). Pointers rather than vectors as arguments: passing wide
// vectors by value between functions would depend on the caller's instruction set. Lanes
// where the result would be wrong (n outside [-1022, 1023], NaN) are flagged in `outside`.

template <int Lanes, Arguments Kind = Arguments::Any>
__attribute__((always_inline)) inline void expPacket(const double* in, double* out,
                                                     typename Vec<Lanes>::U& outside) {
    using D = typename Vec<Lanes>::D;
    using U = typename Vec<Lanes>::U;
    D x;
    std::memcpy(&x, in, sizeof x);
    const D shifted = x * kLog2e + kShifter;
    const D n = shifted - kShifter;
    const D r = (x - n * kLn2Hi) - n * kLn2Lo;
    // exp(r) = sum r^k / k!, k = 0..12: the first omitted term is below 2.4e-16 of exp(r) for
    // |r| <= ln2/2 (degree 13 would cost one more multiply-add for a few 1e-17).
    const D r2 = r * r;
    const D r4 = r2 * r2;
    const D r8 = r4 * r4;
    const D a0 = 1.0 + r;
    const D a1 = 1.0 / 2 + r * (1.0 / 6);
    const D a2 = 1.0 / 24 + r * (1.0 / 120);
    const D a3 = 1.0 / 720 + r * (1.0 / 5040);
    const D a4 = 1.0 / 40320 + r * (1.0 / 362880);
    const D a5 = 1.0 / 3628800 + r * (1.0 / 39916800);
    constexpr double a6 = 1.0 / 479001600;
    const D b0 = a0 + r2 * a1;
    const D b1 = a2 + r2 * a3;
    const D b2 = a4 + r2 * a5;
    const D c0 = b0 + r4 * b1;
    const D c1 = b2 + r4 * a6;
    const D poly = c0 + r8 * c1;
    // 2^n: n sits in the low bits of `shifted`; move it into the exponent field.
    U bits;
    std::memcpy(&bits, &shifted, sizeof bits);
    const U exponent = (bits << 52) + kOneBits;
    D scale;
    std::memcpy(&scale, &exponent, sizeof scale);
    const D result = poly * scale;
    std::memcpy(out, &result, sizeof result);
    // 2^n is built right only for n in [-1022, 1023]. With m = n + 1022 as an unsigned
    // integer, m >> 11 is non-zero for m >= 2048 and for negative n, (m + 2) >> 11 for m of
    // 2046 and 2047; NaN, inf and huge x leave no integer in `shifted` and land there too.
    // Integer arithmetic, not comparisons: GCC turns 512-bit vector comparisons into one
    // scalar comparison a lane.
    const U m = bits + (1022 - kShifterBits);
    if constexpr (Kind == Arguments::Any) {
        outside |= (m >> 11) | ((m + 2) >> 11);
    } else if constexpr (Kind == Arguments::NotPositive) {
        // x <= 0 (RBF): only n < -1022 can go wrong, and it sets m's top bit; NaN needs no
        // flag, it comes out as NaN.
        outside |= m;
    }
}

template <int Lanes>
__attribute__((always_inline)) inline void expSpan(const double* x, double* y, std::size_t count) {
    using U = typename Vec<Lanes>::U;
    U outside{};
    std::size_t i = 0;
    for (; i + Lanes <= count; i += Lanes) {
        expPacket<Lanes>(x + i, y + i, outside);
    }
    if (i < count) {
        // The tail through a padded packet.
        double inTail[Lanes] = {};
        double outTail[Lanes];
        std::memcpy(inTail, x + i, (count - i) * sizeof(double));
        expPacket<Lanes>(inTail, outTail, outside);
        std::memcpy(y + i, outTail, (count - i) * sizeof(double));
    }
    std::uint64_t any = 0;
    for (int lane = 0; lane < Lanes; ++lane) {
        any |= outside[lane];
    }
    if (any != 0) {
        // Rare: some argument out of range or NaN; let the C library decide those (denormals,
        // 0, inf, NaN).
        for (std::size_t j = 0; j < count; ++j) {
            if (!(x[j] >= kLowest && x[j] <= kHighest)) {
                y[j] = std::exp(x[j]);
            }
        }
    }
}

// What a call of the RBF sum can be compiled without: a run-time width (the controller's two
// features unroll the column loop), the add of `extra` when it is 0, the range check when no
// argument can fall below -708.
struct RbfShape {
    std::size_t width; ///< 0: any width, read from the terms
    bool extra;
    bool checked;
};

// Lanes support vectors from `first`: coefficients . exp(-gamma (|s - x|^2 + extra)), added
// to `sum`. `x` has `width` entries (zeros past the caller's features).
template <int Lanes, RbfShape Shape>
__attribute__((always_inline)) inline void
rbfPacket(const RbfTerms& t, std::size_t first, const double* x, double extra,
          typename Vec<Lanes>::D& sum, typename Vec<Lanes>::U& outside) {
    using D = typename Vec<Lanes>::D;
    // No lambdas or helper calls here: a helper not inlined would be compiled for the
    // baseline and take or return wide vectors through an incompatible calling convention.
    const std::size_t width = Shape.width == 0 ? t.width : Shape.width;
    D distance{};
    for (std::size_t j = 0; j < width; ++j) {
        D s;
        std::memcpy(&s, t.vectors + j * t.count + first, sizeof s);
        const D d = s - x[j];
        distance = j == 0 ? d * d : distance + d * d;
    }
    if constexpr (Shape.extra) {
        distance = distance + extra;
    }
    const D argument = distance * -t.gamma;
    double arguments[Lanes];
    double values[Lanes];
    std::memcpy(arguments, &argument, sizeof argument);
    expPacket<Lanes, Shape.checked ? Arguments::NotPositive : Arguments::Unchecked>(
        arguments, values, outside);
    D k;
    D c;
    std::memcpy(&k, values, sizeof k);
    std::memcpy(&c, t.coefficients + first, sizeof c);
    sum = sum + c * k;
}

// The scalar form of one term, for the last vectors and for the rare slow path.
inline double rbfTerm(const RbfTerms& t, std::size_t v, const double* x, double extra) {
    double distance = 0.0;
    for (std::size_t j = 0; j < t.width; ++j) {
        const double d = t.vectors[j * t.count + v] - x[j];
        distance += d * d;
    }
    return t.coefficients[v] * std::exp((distance + extra) * -t.gamma);
}

template <int Lanes, RbfShape Shape>
__attribute__((always_inline)) inline double rbfSumOf(const RbfTerms& t, const double* x,
                                                      double extra) {
    using D = typename Vec<Lanes>::D;
    using U = typename Vec<Lanes>::U;
    // Two packets a step, with their own sums: two independent chains through the exp for the
    // processor to overlap.
    D sum0{};
    D sum1{};
    U outside{};
    std::size_t i = 0;
    for (; i + 2 * Lanes <= t.count; i += 2 * Lanes) {
        rbfPacket<Lanes, Shape>(t, i, x, extra, sum0, outside);
        rbfPacket<Lanes, Shape>(t, i + Lanes, x, extra, sum1, outside);
    }
    if (i + Lanes <= t.count) {
        rbfPacket<Lanes, Shape>(t, i, x, extra, sum0, outside);
        i += Lanes;
    }
    const D sum = sum0 + sum1;
    std::uint64_t any = 0;
    double total = 0.0;
    for (int lane = 0; lane < Lanes; ++lane) {
        any |= outside[lane];
        total += sum[lane];
    }
    if ((any >> 63) != 0) {
        // Rare: an argument below about -708 (a support vector far from x); the C library's
        // exp for every term.
        total = 0.0;
        i = 0;
    }
    for (; i < t.count; ++i) {
        total += rbfTerm(t, i, x, extra);
    }
    return total;
}

// True when no exp argument -gamma (|s - x|^2 + extra) can fall below -708:
// |s - x| <= |s| + |x| <= maxNorm + |x|.
inline bool withinRange(const RbfTerms& t, const double* x, double extra) {
    if (!(t.maxNorm > 0.0)) {
        return false;
    }
    double squares = 0.0;
    for (std::size_t j = 0; j < t.width; ++j) {
        squares += x[j] * x[j];
    }
    const double reach = t.maxNorm + std::sqrt(squares);
    return t.gamma * (reach * reach + extra) <= 700.0; // margin for rounding
}

template <int Lanes>
__attribute__((always_inline)) inline double rbfSum(const RbfTerms& t, const double* x,
                                                    double extra) {
    // The controller's case (two features, nothing beyond, near the support vectors) gets its
    // own instantiation; everything else the general one.
    if (t.width == 2 && extra == 0.0 && withinRange(t, x, extra)) {
        return rbfSumOf<Lanes, RbfShape{2, false, false}>(t, x, extra);
    }
    return rbfSumOf<Lanes, RbfShape{0, true, true}>(t, x, extra);
}

void expBaseline(const double* x, double* y, std::size_t count) {
    expSpan<2>(x, y, count);
}
double rbfBaseline(const RbfTerms& t, const double* x, double extra) {
    return rbfSum<2>(t, x, extra);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ZMP_SIMD_X86_VARIANTS 1
__attribute__((target("arch=x86-64-v3"))) void expV3(const double* x, double* y,
                                                     std::size_t count) {
    expSpan<4>(x, y, count);
}
__attribute__((target("arch=x86-64-v4"))) void expV4(const double* x, double* y,
                                                     std::size_t count) {
    expSpan<8>(x, y, count);
}
__attribute__((target("arch=x86-64-v3"))) double rbfV3(const RbfTerms& t, const double* x,
                                                       double extra) {
    return rbfSum<4>(t, x, extra);
}
__attribute__((target("arch=x86-64-v4"))) double rbfV4(const RbfTerms& t, const double* x,
                                                       double extra) {
    return rbfSum<8>(t, x, extra);
}
#endif

bool supported(SimdIsa isa) {
    switch (isa) {
    case SimdIsa::Baseline:
        return true;
#ifdef ZMP_SIMD_X86_VARIANTS
    case SimdIsa::X86_64_V3:
        return __builtin_cpu_supports("x86-64-v3");
    case SimdIsa::X86_64_V4:
        return __builtin_cpu_supports("x86-64-v4");
#else
    case SimdIsa::X86_64_V3:
    case SimdIsa::X86_64_V4:
        return false;
#endif
    }
    return false;
}

void requireSupported(SimdIsa isa) {
    if (!supported(isa)) {
        throw std::invalid_argument("this processor cannot run " + std::string(toString(isa)));
    }
}

// The variants of one kernel, by instruction set.
template <typename Function> struct Variants {
    Function baseline;
    Function v3;
    Function v4;

    Function pick(SimdIsa isa) const {
#ifdef ZMP_SIMD_X86_VARIANTS
        if (isa == SimdIsa::X86_64_V3) {
            return v3;
        }
        if (isa == SimdIsa::X86_64_V4) {
            return v4;
        }
#endif
        return baseline;
    }
};

using ExpFunction = void (*)(const double*, double*, std::size_t);
using RbfFunction = double (*)(const RbfTerms&, const double*, double);

#ifdef ZMP_SIMD_X86_VARIANTS
constexpr Variants<ExpFunction> kExp{&expBaseline, &expV3, &expV4};
constexpr Variants<RbfFunction> kRbf{&rbfBaseline, &rbfV3, &rbfV4};
#else
constexpr Variants<ExpFunction> kExp{&expBaseline, &expBaseline, &expBaseline};
constexpr Variants<RbfFunction> kRbf{&rbfBaseline, &rbfBaseline, &rbfBaseline};
#endif

void checkSpans(std::span<const double> x, std::span<double> y) {
    if (x.size() != y.size()) {
        throw std::invalid_argument("vectorExp: x and y differ in size");
    }
}

// x padded with zeros to the model's width, on the stack for the widths a controller has.
template <typename Use> double withPaddedX(const RbfTerms& t, std::span<const double> x, Use use) {
    constexpr std::size_t kOnStack = 64;
    if (x.size() >= t.width) {
        return use(x.data());
    }
    if (t.width <= kOnStack) {
        double padded[kOnStack] = {};
        std::copy(x.begin(), x.end(), padded);
        return use(padded);
    }
    std::vector<double> padded(t.width, 0.0);
    std::copy(x.begin(), x.end(), padded.begin());
    return use(padded.data());
}

} // namespace

std::string_view toString(SimdIsa isa) {
    switch (isa) {
    case SimdIsa::Baseline:
        return "x86-64 baseline";
    case SimdIsa::X86_64_V3:
        return "x86-64-v3 (AVX2)";
    case SimdIsa::X86_64_V4:
        return "x86-64-v4 (AVX-512)";
    }
    return "?";
}

std::vector<SimdIsa> supportedSimdIsas() {
    std::vector<SimdIsa> isas;
    for (const SimdIsa isa : {SimdIsa::Baseline, SimdIsa::X86_64_V3, SimdIsa::X86_64_V4}) {
        if (supported(isa)) {
            isas.push_back(isa);
        }
    }
    return isas;
}

SimdIsa bestSimdIsa() {
    static const SimdIsa best = supportedSimdIsas().back();
    return best;
}

void vectorExp(std::span<const double> x, std::span<double> y) {
    static const ExpFunction best = kExp.pick(bestSimdIsa());
    checkSpans(x, y);
    best(x.data(), y.data(), x.size());
}

void vectorExp(std::span<const double> x, std::span<double> y, SimdIsa isa) {
    requireSupported(isa);
    checkSpans(x, y);
    kExp.pick(isa)(x.data(), y.data(), x.size());
}

double rbfWeightedSum(const RbfTerms& terms, std::span<const double> x, double extra) {
    static const RbfFunction best = kRbf.pick(bestSimdIsa());
    return withPaddedX(terms, x, [&](const double* padded) { return best(terms, padded, extra); });
}

double rbfWeightedSum(const RbfTerms& terms, std::span<const double> x, double extra, SimdIsa isa) {
    requireSupported(isa);
    const RbfFunction f = kRbf.pick(isa);
    return withPaddedX(terms, x, [&](const double* padded) { return f(terms, padded, extra); });
}

} // namespace zmp::control
