#pragma once
// The line zmp-robot-sim serves the robot on: a pseudo-terminal or a TCP port. POSIX, one thread.

#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>

namespace zmp::sim {

/// The port could not be opened (a pseudo-terminal, a socket, the link's symlink).
class PortError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class BytePort {
public:
    using OnBytes = std::function<void(std::span<const std::uint8_t>)>;

    virtual ~BytePort() = default;

    /// Waits up to `timeoutS` for bytes (or a console coming or going) and hands what arrived
    /// to `onBytes`. Returns true when a console connected during the wait.
    virtual bool wait(double timeoutS, const OnBytes& onBytes) = 0;
    /// Writes without blocking; bytes that do not fit, or with no console, are dropped.
    virtual void write(std::span<const std::uint8_t> bytes) = 0;
    /// A console has the line open.
    virtual bool connected() const = 0;
    /// Where a console connects ("/dev/pts/3", "127.0.0.1:5760").
    virtual std::string address() const = 0;

    /// The console sent a valid frame (the server saw it decoded): it is using the line.
    virtual void noteValidFrame() {}

    std::uint64_t bytesDropped() const { return dropped_; }

protected:
    std::uint64_t dropped_ = 0;
};

} // namespace zmp::sim
