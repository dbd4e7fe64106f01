#pragma once
// The robot's end for the link tests: the firmware's own rules (firmware/zmp_robot.h, the one
// robot side, which the simulator runs too) on a test board whose sensor frames are a known
// function of their robot time, so a test can tell any frame the console accepted from a
// corrupted one. The board's clock is the robot's: it advances one period per sensor frame
// sent (a test may stream faster or slower than real time; the robot's watchdog counts in the
// robot's time).

#include "link/Decoder.h"
#include "link/MonotonicClock.h"
#include "link/WireConversion.h"

#include <zmp_robot.h>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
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

struct RobotIdentity {
    std::uint32_t robotId = 1;
    std::uint32_t periodUs = 10000;
    bool reportsServoPositions = true;
};

class RobotSide {
public:
    using Write = std::function<void(std::span<const std::uint8_t>)>;

    explicit RobotSide(Write write, RobotIdentity identity = {})
        : write_(std::move(write)) {
        zmp_robot_config config{};
        config.robot_id = identity.robotId;
        config.period_us = identity.periodUs;
        config.period_step_us = 1000;
        config.command_timeout_ms = 500; // docs/protocol.md, "Timing"
        config.reports_positions = identity.reportsServoPositions ? 1 : 0;
        for (int j = 0; j < kJointCount; ++j) {
            config.min_target[j] = -kMaxWireAngleUnits;
            config.max_target[j] = kMaxWireAngleUnits;
        }
        board_.context = this;
        board_.status = [](void*) -> std::uint16_t {
            return 0;
        };
        board_.sample = [](void* c, std::uint16_t forces[ZMP_SENSOR_COUNT],
                           std::int16_t positions[ZMP_JOINT_COUNT]) {
            const SensorFrame s = frameAt(static_cast<RobotSide*>(c)->timeUs());
            std::copy(s.forces.begin(), s.forces.end(), forces);
            for (int j = 0; j < kJointCount; ++j) {
                positions[j] =
                    wire::angleToWire((*s.servoPositions)[static_cast<std::size_t>(j)], "position");
            }
        };
        board_.set_targets = [](void* c, const std::int16_t*) {
            static_cast<RobotSide*>(c)->targetsSet_ = true;
        };
        board_.hold_posture = [](void*) {
        };
        board_.uart_write = [](void* c, const std::uint8_t* bytes, std::size_t length) {
            static_cast<RobotSide*>(c)->write_({bytes, length});
        };
        board_.clock_ms = [](void* c) {
            return static_cast<std::uint32_t>(static_cast<RobotSide*>(c)->robotTimeUs / 1000);
        };
        if (zmp_robot_init(&robot_, &config, &board_) != 0) {
            qFatal("the test robot's configuration was refused");
        }
        timer_.setTimerType(Qt::PreciseTimer);
        QObject::connect(&timer_, &QTimer::timeout, [this] { sendOne(); });
    }
    RobotSide(const RobotSide&) = delete;
    RobotSide& operator=(const RobotSide&) = delete;

    /// Bytes from the console. Each command the robot applies is recorded with its sequence
    /// number (a decoder of the test's own watches the same bytes: the board sees only targets).
    void receive(std::span<const std::uint8_t> bytes) {
        for (const std::uint8_t byte : bytes) {
            const std::optional<Frame> frame = observer_.push(byte);
            targetsSet_ = false;
            zmp_robot_receive(&robot_, &byte, 1);
            if (targetsSet_ && frame) {
                commandSeqs.push_back(frame->seq);
                commands.push_back(std::get<JointCommand>(frame->message));
            }
        }
    }

    void startStreaming(std::chrono::milliseconds interval) { timer_.start(interval); }
    void stopStreaming() { timer_.stop(); }
    [[nodiscard]] bool streaming() const { return timer_.isActive(); }

    /// One period: a sensor frame (if the console said HELLO), then the robot's clock advances
    /// one period. Its sequence number, or nothing.
    std::optional<std::uint16_t> sendOne() {
        zmp_robot_period(&robot_);
        if (!zmp_robot_streaming(&robot_)) {
            return std::nullopt;
        }
        ++framesSent;
        robotTimeUs += zmp_robot_period_us(&robot_);
        return robot_.last_sensor_seq;
    }

    void setWrite(Write write) { write_ = std::move(write); }

    [[nodiscard]] bool holding() const { return zmp_robot_holding(&robot_) != 0; }
    /// The robot's decoder: what it received from the console.
    [[nodiscard]] DecoderStats received() const { return toDecoderStats(robot_.decoder.stats); }

    std::vector<JointCommand> commands;
    std::vector<std::uint16_t> commandSeqs;
    int framesSent = 0;
    /// The robot's clock in us (its board counts milliseconds; frames carry ms * 1000).
    std::uint64_t robotTimeUs = 0;

private:
    [[nodiscard]] std::uint32_t timeUs() const {
        return static_cast<std::uint32_t>(robotTimeUs / 1000) * 1000u;
    }

    Write write_;
    zmp_board board_{};
    zmp_robot robot_{};
    Decoder observer_;
    bool targetsSet_ = false;
    QTimer timer_;
};

} // namespace zmp::link::test
