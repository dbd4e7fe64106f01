#pragma once
// The robot's end for the link tests: core/link's RobotEndpoint (the protocol's robot-side
// rules over the real codec) streaming sensor frames whose content is a known function of their
// robot time, so a test can tell any frame the console accepted from a corrupted one.

#include "link/MonotonicClock.h"
#include "link/RobotEndpoint.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace zmp::link::test {

/// The frame the robot sends at robot time `timeUs`: every field derived from it.
inline SensorFrame frameAt(std::uint32_t timeUs) {
    SensorFrame s;
    s.robotTimeUs = timeUs;
    const std::uint32_t k = timeUs / 1000;
    for (int i = 0; i < kSensorCount; ++i) {
        s.forces[static_cast<std::size_t>(i)] =
            static_cast<std::uint16_t>((k * 131u + static_cast<std::uint32_t>(i) * 977u) & 0xFFFFu);
    }
    JointAngles q{};
    for (int j = 0; j < kJointCount; ++j) {
        q[static_cast<std::size_t>(j)] =
            static_cast<double>(static_cast<int>((k * 37u + j * 11u) % 20001u) - 10000) / 10000.0;
    }
    s.servoPositions = q;
    return s;
}

/// True when `s` is exactly what frameAt(s.robotTimeUs) sends (status bits aside).
inline bool isIntact(const SensorFrame& s) {
    const SensorFrame expected = frameAt(s.robotTimeUs);
    return s.forces == expected.forces && s.servoPositions == expected.servoPositions;
}

/// Runs the event loop until `done()` or the timeout; unlike QTRY_* (which sleeps 10 ms between
/// turns of the loop) timers keep their rate meanwhile. Checked every millisecond.
template <class Done> bool runUntil(Done&& done, int timeoutMs) {
    QEventLoop loop;
    QTimer check;
    QElapsedTimer clock;
    clock.start();
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done() || clock.elapsed() > timeoutMs) {
            loop.quit();
        }
    });
    check.start(1);
    if (!done()) {
        loop.exec();
    }
    return done();
}

class RobotSide {
public:
    using Write = std::function<void(std::span<const std::uint8_t>)>;

    explicit RobotSide(Write write, RobotIdentity identity = {})
        : endpoint(identity, [this](std::span<const std::uint8_t> b) { write_(b); })
        , write_(std::move(write))
        , periodUs_(identity.periodUs) {
        endpoint.onCommand([this](std::uint16_t seq, const JointCommand& c) {
            commandSeqs.push_back(seq);
            commands.push_back(c);
        });
        timer_.setTimerType(Qt::PreciseTimer);
        QObject::connect(&timer_, &QTimer::timeout, [this] { sendOne(); });
    }

    static std::int64_t nowUs() { return monotonicNs() / 1000; }

    void receive(std::span<const std::uint8_t> bytes) {
        endpoint.receive(bytes, nowUs());
        endpoint.poll(nowUs());
    }

    void startStreaming(std::chrono::milliseconds interval) { timer_.start(interval); }
    void stopStreaming() { timer_.stop(); }
    [[nodiscard]] bool streaming() const { return timer_.isActive(); }

    /// One sensor frame now (if the console said HELLO); robot time advances one period.
    std::optional<std::uint16_t> sendOne() {
        endpoint.poll(nowUs());
        const auto seq = endpoint.sendSensorFrame(frameAt(robotTimeUs));
        if (seq) {
            ++framesSent;
            robotTimeUs += periodUs_;
        }
        return seq;
    }

    void setWrite(Write write) { write_ = std::move(write); }

    RobotEndpoint endpoint;
    std::vector<JointCommand> commands;
    std::vector<std::uint16_t> commandSeqs;
    int framesSent = 0;
    std::uint32_t robotTimeUs = 0;

private:
    Write write_;
    std::uint32_t periodUs_;
    QTimer timer_;
};

} // namespace zmp::link::test
