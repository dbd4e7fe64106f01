#include "sim/PtyPort.h"

#include "sim/PosixWait.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace zmp::sim {

namespace {

std::string systemError(const std::string& what) {
    return what + ": " + std::strerror(errno);
}

/// The termios speed for a standard rate; 0 for a rate termios cannot name (the byte timing is
/// the simulator's own, so the pseudo-terminal's setting is only informative).
speed_t termiosSpeed(int baud) {
    switch (baud) {
    case 9600:
        return B9600;
    case 19200:
        return B19200;
    case 38400:
        return B38400;
    case 57600:
        return B57600;
    case 115200:
        return B115200;
    case 230400:
        return B230400;
    case 460800:
        return B460800;
    case 921600:
        return B921600;
    case 1000000:
        return B1000000;
    default:
        return 0;
    }
}

} // namespace

PtyPort::PtyPort(int baud, const std::filesystem::path& link) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0) {
        throw PortError(systemError("cannot open a pseudo-terminal"));
    }
    std::array<char, 128> name{};
    if (grantpt(master_) != 0 || unlockpt(master_) != 0 ||
        ptsname_r(master_, name.data(), name.size()) != 0) {
        const std::string error = systemError("cannot set up the pseudo-terminal");
        close(master_);
        throw PortError(error);
    }
    slavePath_ = name.data();
    // Raw from the start, so that nothing the console sends before it sets the line up itself
    // is echoed or cooked.
    const int slave = open(slavePath_.c_str(), O_RDWR | O_NOCTTY);
    if (slave >= 0) {
        termios t{};
        if (tcgetattr(slave, &t) == 0) {
            cfmakeraw(&t);
            if (const speed_t speed = termiosSpeed(baud); speed != 0) {
                cfsetspeed(&t, speed);
            }
            tcsetattr(slave, TCSANOW, &t);
        }
        close(slave);
    }
    if (!link.empty()) {
        std::error_code ec;
        const auto status = std::filesystem::symlink_status(link, ec);
        if (std::filesystem::is_symlink(status)) {
            std::filesystem::remove(link, ec);
        } else if (std::filesystem::exists(status)) {
            close(master_);
            throw PortError("--link " + link.string() + ": exists and is not a symlink");
        }
        std::filesystem::create_symlink(slavePath_, link, ec);
        if (ec) {
            close(master_);
            throw PortError("--link " + link.string() + ": " + ec.message());
        }
        link_ = link;
    }
}

PtyPort::~PtyPort() {
    if (!link_.empty()) {
        std::error_code ec;
        if (std::filesystem::read_symlink(link_, ec) == slavePath_) {
            std::filesystem::remove(link_, ec);
        }
    }
    close(master_);
}

bool PtyPort::refresh() {
    pollfd p{master_, POLLIN, 0};
    if (poll(&p, 1, 0) < 0) {
        return false;
    }
    const bool open = (p.revents & POLLHUP) == 0;
    const bool opened = open && !connected_;
    connected_ = open;
    return opened;
}

bool PtyPort::wait(double timeoutS, const OnBytes& onBytes) {
    if (!connected_) {
        // No console: the master reports a hang-up at once, so waiting on it would spin. Sleep,
        // at most 10 ms, then look again.
        sleepFor(timeoutS < 0.01 ? timeoutS : 0.01);
        const bool opened = refresh();
        if (opened) {
            readAll(onBytes);
        }
        return opened;
    }
    pollfd p{master_, POLLIN, 0};
    if (waitForEvents(&p, 1, timeoutS) > 0) {
        if ((p.revents & POLLIN) != 0) {
            readAll(onBytes);
        }
        if ((p.revents & POLLHUP) != 0) {
            connected_ = false;
        }
    }
    return false;
}

void PtyPort::readAll(const OnBytes& onBytes) {
    std::array<std::uint8_t, 512> buffer{};
    for (;;) {
        const ssize_t n = read(master_, buffer.data(), buffer.size());
        if (n > 0) {
            onBytes(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
            continue;
        }
        if (n < 0 && errno == EIO) {
            connected_ = false; // the console closed the slave
        }
        return; // EAGAIN: all read
    }
}

void PtyPort::write(std::span<const std::uint8_t> bytes) {
    if (!connected_) {
        dropped_ += bytes.size();
        return;
    }
    const ssize_t n = ::write(master_, bytes.data(), bytes.size());
    const std::size_t written = n > 0 ? static_cast<std::size_t>(n) : 0;
    dropped_ += bytes.size() - written;
}

} // namespace zmp::sim
