#include "control/TextFile.h"

namespace zmp::control {

void writeTextFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    out << text;
    out.flush();
    if (!out) {
        throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
    }
}

} // namespace zmp::control
