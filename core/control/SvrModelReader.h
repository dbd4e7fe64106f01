#pragma once

#include "control/SvrModel.h"

#include <filesystem>
#include <istream>
#include <string>

namespace zmp::control {

/// Limits that keep a hostile or corrupt file from asking for absurd amounts of memory.
struct SvrModelLimits {
    long long maxSupportVectors = 10'000'000;
    long long maxFeatureIndex = 4096;
    long long maxDenseValues = 64LL << 20; ///< support vectors x features, 512 MiB of doubles
};

/// Reads a model in libsvm's text format, as svm-train -s 3 or -s 4 and svm_save_model write it
/// (any kernel but "precomputed"). Our own parser: libsvm's loader trusts its input. Every
/// problem is an InputError "source:line: what", e.g. a truncated file, a bad number, an unknown
/// kernel, a count that disagrees with the lines, a classifier, indices out of order or absurd.
SvrModel readSvrModel(std::istream& in, const std::string& source,
                      const SvrModelLimits& limits = {});

/// The same from a file; FileError when it cannot be opened or read.
SvrModel loadSvrModel(const std::filesystem::path& path, const SvrModelLimits& limits = {});

} // namespace zmp::control
