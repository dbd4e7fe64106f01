#include "sim/TcpPort.h"

#include "sim/PosixWait.h"

#include <arpa/inet.h>
#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

namespace zmp::sim {

namespace {

std::string systemError(const std::string& what) {
    return what + ": " + std::strerror(errno);
}

} // namespace

TcpPort::TcpPort(int port, const std::string& bindAddress, double idleReplaceS)
    : bindAddress_(bindAddress)
    , idleReplace_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(idleReplaceS))) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    if (port < 0 || port > 65535 ||
        inet_pton(AF_INET, bindAddress.c_str(), &address.sin_addr) != 1) {
        throw PortError("cannot listen on '" + bindAddress + ":" + std::to_string(port) +
                        "': not an IPv4 address and port");
    }
    loopback_ = (ntohl(address.sin_addr.s_addr) >> 24) == 127;
    listener_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (listener_ < 0) {
        throw PortError(systemError("cannot open a TCP socket"));
    }
    const int yes = 1;
    setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        listen(listener_, 1) != 0) {
        const std::string error =
            systemError("cannot listen on " + bindAddress + ":" + std::to_string(port));
        close(listener_);
        throw PortError(error);
    }
    socklen_t length = sizeof address;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
}

TcpPort::~TcpPort() {
    disconnect();
    close(listener_);
}

std::string TcpPort::address() const {
    return bindAddress_ + ":" + std::to_string(port_);
}

bool TcpPort::accept() {
    const int fd = accept4(listener_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
        return false;
    }
    if (client_ >= 0) {
        if (Clock::now() - lastValid_ < idleReplace_) {
            close(fd); // one console at a time: this one is at work
            return false;
        }
        disconnect(); // silent for the idle time: the newcomer takes the line
    }
    const int yes = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    client_ = fd;
    lastValid_ = Clock::now();
    // The lead-in (docs/protocol.md): a line newly opened starts with a delimiter, so that
    // this console's decoder is in step from the robot's first frame (its HELLO).
    const std::uint8_t leadIn = 0x00;
    if (send(fd, &leadIn, 1, MSG_NOSIGNAL | MSG_DONTWAIT) != 1) {
        disconnect();
        return false;
    }
    return true;
}

void TcpPort::disconnect() {
    if (client_ >= 0) {
        close(client_);
        client_ = -1;
    }
}

bool TcpPort::wait(double timeoutS, const OnBytes& onBytes) {
    std::array<pollfd, 2> fds{pollfd{listener_, POLLIN, 0}, pollfd{client_, POLLIN, 0}};
    const nfds_t count = client_ >= 0 ? 2 : 1;
    if (waitForEvents(fds.data(), count, timeoutS) <= 0) {
        return false;
    }
    if (count == 2 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
        readAll(onBytes);
    }
    return (fds[0].revents & POLLIN) != 0 && accept();
}

void TcpPort::readAll(const OnBytes& onBytes) {
    std::array<std::uint8_t, 512> buffer{};
    while (client_ >= 0) {
        const ssize_t n = recv(client_, buffer.data(), buffer.size(), 0);
        if (n > 0) {
            onBytes(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
            continue;
        }
        if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
            disconnect(); // the console closed, or the connection broke
        }
        return;
    }
}

void TcpPort::write(std::span<const std::uint8_t> bytes) {
    if (client_ < 0) {
        dropped_ += bytes.size();
        return;
    }
    const ssize_t n = send(client_, bytes.data(), bytes.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
        disconnect();
    }
    const std::size_t written = n > 0 ? static_cast<std::size_t>(n) : 0;
    dropped_ += bytes.size() - written;
}

} // namespace zmp::sim
