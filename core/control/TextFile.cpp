#include "control/TextFile.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace zmp::control {

std::string readBounded(std::istream& in, const std::string& source, std::size_t limit) {
    std::string text;
    std::vector<char> buffer(std::size_t{1} << 16);
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        if (text.size() + got > limit) {
            throw InputError(source + ": more than " + std::to_string(limit >> 20) +
                             " MiB: not a file this program reads (a device or a wrong file?)");
        }
        text.append(buffer.data(), got);
    }
    if (in.bad()) {
        throw FileError("cannot read " + source + ": " + std::strerror(errno));
    }
    return text;
}

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
    struct stat sa {};
    struct stat sb {};
    return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

void refuseOutputOnInput(const std::filesystem::path& output,
                         std::initializer_list<std::filesystem::path> inputs) {
    for (const auto& input : inputs) {
        if (!input.empty() && sameFile(output, input)) {
            throw InputError(output.string() + " is the input " + input.string() +
                             " (the same file, perhaps through a link): writing it would "
                             "destroy what is read; choose another output");
        }
    }
}

namespace {

// A symlink is written through: its target is replaced, the link stays.
std::filesystem::path resolvedTarget(const std::filesystem::path& path) {
    std::error_code error;
    if (std::filesystem::is_symlink(path, error)) {
        const auto target = std::filesystem::weakly_canonical(path, error);
        if (!error) {
            return target;
        }
    }
    return path;
}

[[noreturn]] void failWrite(const std::filesystem::path& path, int error) {
    throw FileError("cannot write " + path.string() + ": " + std::strerror(error));
}

} // namespace

ReplacingFile::ReplacingFile(const std::filesystem::path& path)
    : target_(resolvedTarget(path)) {
    std::error_code error;
    if (std::filesystem::is_directory(target_, error)) {
        throw FileError("cannot write " + path.string() + ": it is a directory");
    }
    const std::filesystem::path folder =
        target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
    std::string pattern = (folder / ("." + target_.filename().string() + ".XXXXXX")).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
        failWrite(path, errno);
    }
    // The file keeps the mode it had; a new one gets what the umask gives any new file.
    struct stat existing {};
    mode_t mode = 0;
    if (::stat(target_.c_str(), &existing) == 0) {
        mode = existing.st_mode & 07777;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    ::fchmod(fd, mode);
    ::close(fd);
    temporary_ = pattern;
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        const int e = errno;
        std::filesystem::remove(temporary_, error);
        failWrite(path, e);
    }
}

ReplacingFile::~ReplacingFile() {
    if (!committed_) {
        out_.close();
        std::error_code error;
        std::filesystem::remove(temporary_, error);
    }
}

void ReplacingFile::commit() {
    out_.flush();
    const bool written = static_cast<bool>(out_);
    const int writeError = errno;
    out_.close();
    if (!written || out_.fail()) {
        failWrite(target_, writeError != 0 ? writeError : EIO);
    }
    // The bytes reach the disk before the name points at them (a crash leaves old or new).
    const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int e = errno;
        if (fd >= 0) {
            ::close(fd);
        }
        failWrite(target_, e);
    }
    ::close(fd);
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
        failWrite(target_, errno);
    }
    committed_ = true;
}

void writeTextFile(const std::filesystem::path& path, const std::string& text) {
    ReplacingFile file(path);
    file.stream() << text;
    file.commit();
}

} // namespace zmp::control
