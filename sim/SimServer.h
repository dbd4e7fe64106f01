#pragma once
// zmp-robot-sim's run loop (docs/simulator.md, "Modes"): a Simulator served on a BytePort.
//  - Real time: one control period per period of the wall clock; the line's byte timing at the
//    chosen baud rate holds back every frame, both ways, until a real line would have carried
//    it.
//  - As fast as possible, in lock-step with the console: once the robot streams, the next period
//    is simulated as soon as the command answering the last frame (or a HOLD) arrives. A console
//    that stays silent for the stall timeout sets the robot back to real-time pacing until it
//    answers again, so that the robot's own watchdog still sees the silence.

#include "sim/BytePort.h"
#include "sim/SerialLine.h"
#include "sim/Simulator.h"

#include <atomic>
#include <cstdint>
#include <deque>
#include <vector>

namespace zmp::sim {

enum class Pace { RealTime, Fast };

struct ServerConfig {
    Pace pace = Pace::RealTime;
    int baud = 115200;
    /// Fast mode: wall time without an answer after which pacing falls back to real time.
    double stallTimeoutS = 0.25;
    /// Stop after this much simulated time (0: run until stopped).
    double durationS = 0;
    /// Real time: the robot's transmit buffer; frames that do not fit are dropped (the line is
    /// too slow for the traffic, e.g. 100 Hz at 9600 baud).
    std::size_t transmitBufferBytes = 256;
};

struct ServerStats {
    std::uint64_t periods = 0;
    std::uint64_t overruns = 0;        ///< real time: periods started late by more than one period
    std::uint64_t stalls = 0;          ///< fast mode: waits that ran into the stall timeout
    std::uint64_t bytesOverflowed = 0; ///< real time: frames dropped, the line being too slow
    double slowestPeriodS = 0;         ///< the longest wall time one period's simulation took
    double latestStartS = 0;           ///< real time: the most a period started after it was due
    double wallS = 0;
};

class SimServer {
public:
    SimServer(Simulator& simulator, BytePort& port, const ServerConfig& config);

    /// Runs until `stop` turns true or the duration is reached.
    void run(const std::atomic<bool>& stop);

    const ServerStats& stats() const { return stats_; }

private:
    struct Timed {
        double dueS;
        std::vector<std::uint8_t> bytes;
    };

    double wallNow() const;
    /// Hands over the bytes whose time has come (real time), both ways.
    void release(double now);
    double nextRelease() const;

    Simulator& simulator_;
    BytePort& port_;
    ServerConfig config_;
    ServerStats stats_;
    SerialLine toConsole_;
    SerialLine fromConsole_;
    std::deque<Timed> outgoing_;
    std::deque<Timed> incoming_;
    double startS_ = 0;
};

} // namespace zmp::sim
