#include "StandardStreams.h"

#include "CliOptions.h"

#include <cerrno>
#include <clocale>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace zmp::cli {

void guardStandardStreams() {
    for (int fd = 0; fd <= 2; ++fd) {
        if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
            // Read-only for an output, write-only for the input: any use of it fails (EBADF),
            // as it would have on the closed stream, and is reported.
            const int flags = fd == 0 ? O_WRONLY : O_RDONLY;
            const int opened = ::open("/dev/null", flags | O_CLOEXEC);
            if (opened != -1 && opened != fd) {
                ::dup2(opened, fd);
                ::close(opened);
            }
        }
    }
}

void useLocaleFreeNumbers() {
    std::setlocale(LC_NUMERIC, "C");
}

int finishStandardOutput(const char* program, int status) {
    errno = 0;
    const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
    if (!failed) {
        return status;
    }
    // errno names the reason when the flush failed; an earlier failed write left only ferror.
    std::fprintf(stderr, "%s: cannot write the standard output: %s\n", program,
                 errno != 0 ? std::strerror(errno) : "a write failed");
    return status == Ok ? IoError : status;
}

} // namespace zmp::cli
