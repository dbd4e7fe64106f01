#pragma once

#include "control/Errors.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace zmp::control {

/// Opens `path` for reading and hands the stream to `read`; FileError (naming the file and the
/// system's reason) when it cannot be opened or a read fails.
template <typename Read> auto withInputFile(const std::filesystem::path& path, Read&& read) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) {
        throw FileError("cannot read " + path.string() + ": it is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw FileError("cannot open " + path.string() + ": " + std::strerror(errno));
    }
    auto result = read(in);
    if (in.bad()) {
        throw FileError("cannot read " + path.string() + ": " + std::strerror(errno));
    }
    return result;
}

/// Writes `text` to `path` (replacing it); FileError when that fails.
void writeTextFile(const std::filesystem::path& path, const std::string& text);

} // namespace zmp::control
