#pragma once
// The byte timing of one direction of a serial line: at 8N1 a byte takes 10 bit times, and a
// frame cannot start before the previous one has gone out. The pseudo-terminal or socket behind
// zmp-robot-sim passes bytes at once; this says when a real line would have delivered them.

#include <cstddef>
#include <limits>
#include <optional>

namespace zmp::sim {

class SerialLine {
public:
    /// `bufferBytes`: what the sender's transmit buffer holds; a frame that does not fit behind
    /// the bytes still waiting is dropped, as a board's UART driver drops it.
    explicit SerialLine(double baud,
                        std::size_t bufferBytes = std::numeric_limits<std::size_t>::max())
        : byteTimeS_(10.0 / baud)
        , bufferBytes_(bufferBytes) {}

    /// `bytes` handed to the line at `nowS`: the time their last byte reaches the far end, or
    /// nullopt when they do not fit in the buffer.
    std::optional<double> deliver(std::size_t bytes, double nowS) {
        const double start = nowS > freeAtS_ ? nowS : freeAtS_;
        const double waiting = (start - nowS) / byteTimeS_;
        if (waiting + static_cast<double>(bytes) > static_cast<double>(bufferBytes_)) {
            return std::nullopt;
        }
        freeAtS_ = start + static_cast<double>(bytes) * byteTimeS_;
        return freeAtS_;
    }

    double byteTimeS() const { return byteTimeS_; }

private:
    double byteTimeS_;
    std::size_t bufferBytes_;
    double freeAtS_ = 0;
};

} // namespace zmp::sim
