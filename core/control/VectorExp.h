#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace zmp::control {

/// Instruction sets the vectorised exp is compiled for. The build targets the x86-64 baseline
/// (SSE2, two doubles a vector); wider variants are compiled alongside and picked at run time
/// when the processor has them, so one binary runs everywhere.
enum class ExpIsa { Baseline, X86_64_V3, X86_64_V4 };

std::string_view toString(ExpIsa isa);

/// The variants this processor can run, Baseline first.
std::vector<ExpIsa> supportedExpIsas();
/// The variant expInPlace uses: the widest supported one.
ExpIsa bestExpIsa();

/// values[i] = exp(values[i]), vectorised. Within 1e-15 relative of std::exp for arguments in
/// [-708, 709]; arguments outside that range (and NaN) go through std::exp itself.
///
/// Why not Eigen's own exp: on the SSE2 baseline Eigen's vectorised exp for double is slower
/// than the C library's scalar exp, and the exp is most of the cost of an RBF prediction.
void expInPlace(std::span<double> values);
/// The same with a chosen variant; `isa` must be one of supportedExpIsas().
void expInPlace(std::span<double> values, ExpIsa isa);

} // namespace zmp::control
