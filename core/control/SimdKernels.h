#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace zmp::control {

/// The inner loops of the SVR evaluation that need wider vectors than the build gives Eigen.
/// The build targets the x86-64 baseline (SSE2, two doubles a vector) so that one binary runs
/// on any x86-64 machine, and Eigen's vector width is fixed when it is compiled; these kernels
/// are compiled for several instruction sets side by side, and the widest the processor has is
/// picked at run time. Written once with GCC/Clang vector types; nothing here touches Eigen, so
/// compiling a function for a wider instruction set cannot leak wider code into other
/// translation units.
enum class SimdIsa { Baseline, X86_64_V3, X86_64_V4 };

std::string_view toString(SimdIsa isa);

/// The variants this processor can run, Baseline first.
std::vector<SimdIsa> supportedSimdIsas();
/// The variant used when none is named: the widest supported one.
SimdIsa bestSimdIsa();

/// y[i] = exp(x[i]), vectorised; x and y have the same size and must not overlap. Within
/// 1e-15 relative of std::exp for arguments in [-708, 709]; arguments outside that range (and
/// NaN) go through std::exp itself.
///
/// Why not Eigen's own exp: on the SSE2 baseline Eigen's vectorised exp for double is slower
/// than the C library's scalar exp, and the exp is most of the cost of an RBF prediction.
void vectorExp(std::span<const double> x, std::span<double> y);
/// The same with a chosen variant; `isa` must be one of supportedSimdIsas().
void vectorExp(std::span<const double> x, std::span<double> y, SimdIsa isa);

/// The RBF part of an SVR prediction in one pass over the support vectors:
///   sum_i coefficients[i] exp(-gamma (sum_j (s_ij - x_j)^2 + extra)),
/// with the support vectors column-major (s_ij at vectors[j * count + i], count rows, width
/// columns), x_j = 0 for j >= x.size(), and extra the squares of features beyond the width.
/// Squared distances are summed in feature order, as libsvm sums them; the exp is vectorExp's
/// (arguments below -708 go through std::exp).
struct RbfTerms {
    const double* vectors;
    std::size_t count;
    std::size_t width;
    const double* coefficients;
    double gamma;
    /// An upper bound of the support vectors' Euclidean norms (0: unknown). With it, inputs
    /// near the support vectors skip the check for exp arguments below -708.
    double maxNorm = 0.0;
};
double rbfWeightedSum(const RbfTerms& terms, std::span<const double> x, double extra);
double rbfWeightedSum(const RbfTerms& terms, std::span<const double> x, double extra, SimdIsa isa);

} // namespace zmp::control
