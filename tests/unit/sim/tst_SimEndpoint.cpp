// The robot's side of the wire protocol (sim/RobotEndpoint, sim/Simulator), in-process and byte
// level: the console here is core/link's Encoder and Decoder. Oracles: docs/protocol.md (the
// handshake, the period, heartbeat replies, hold, the robot's 500 ms watchdog, NOT_READY,
// OUT_OF_RANGE once per second per joint, at most 10 error reports a second, the fall report),
// and the robot's sequence numbers as counted by the console's own decoder.
#include "sim/Simulator.h"

#include "link/Decoder.h"
#include "link/Encoder.h"

#include "robot/DescriptionLoader.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace zmp;

namespace {

/// The console's end of an in-process link.
class Console {
public:
    explicit Console(const sim::SimulatorConfig& config = {})
        : sim(robot::paperRobot(), config, [this](std::span<const std::uint8_t> bytes) {
            decoder.feed(bytes, [this](const link::Frame& f) { frames.push_back(f); });
        }) {
        sim.endpoint().setEventSink([this](const sim::EndpointEvent& e) { events.push_back(e); });
    }

    void send(const link::Message& m) {
        const link::EncodedFrame f = encoder.encode(m);
        sim.write(f.bytes());
    }

    void hello(std::uint8_t major = ZMP_WIRE_VERSION_MAJOR, std::uint32_t periodUs = 0) {
        link::Hello h;
        h.role = link::Role::Console;
        h.versionMajor = major;
        h.periodUs = periodUs;
        send(h);
    }

    template <class T> std::vector<std::pair<std::uint16_t, T>> take() {
        std::vector<std::pair<std::uint16_t, T>> out;
        for (const auto& f : frames) {
            if (const T* m = std::get_if<T>(&f.message)) {
                out.emplace_back(f.seq, *m);
            }
        }
        return out;
    }

    /// The last sensor frame received and its sequence number (an empty frame if none came).
    std::pair<std::uint16_t, link::SensorFrame> lastSensor() {
        const auto s = take<link::SensorFrame>();
        return s.empty() ? std::pair<std::uint16_t, link::SensorFrame>{} : s.back();
    }

    /// Answers the last sensor frame (if one came) with `targets`, then runs one period.
    void answer(const link::JointAngles& targets) {
        if (!take<link::SensorFrame>().empty()) {
            send(link::JointCommand{lastSensor().first, targets});
        }
        sim.runPeriod();
    }

    bool hasEvent(sim::EndpointEvent::Kind kind) const {
        for (const auto& e : events) {
            if (e.kind == kind) {
                return true;
            }
        }
        return false;
    }

    sim::Simulator sim;
    link::Encoder encoder;
    link::Decoder decoder;
    std::vector<link::Frame> frames;
    std::vector<sim::EndpointEvent> events;
};

link::JointAngles home() {
    return robot::paperRobot().homePosture();
}

} // namespace

class TestSimEndpoint : public QObject {
    Q_OBJECT
private slots:
    void theRobotSaysHelloAndWaitsForAConsole() {
        Console c;
        c.sim.endpoint().announce();
        for (int i = 0; i < 10; ++i) {
            c.sim.runPeriod();
        }
        const auto hellos = c.take<link::Hello>();
        QCOMPARE(hellos.size(), std::size_t{1});
        const link::Hello& h = hellos[0].second;
        QCOMPARE(h.role, link::Role::Robot);
        QCOMPARE(int(h.versionMajor), ZMP_WIRE_VERSION_MAJOR);
        QCOMPARE(int(h.sensorCount), 8);
        QCOMPARE(int(h.jointCount), 7);
        QCOMPARE(h.periodUs, std::uint32_t{10000});
        QVERIFY(h.reportsServoPositions);
        QVERIFY(c.take<link::SensorFrame>().empty()); // no stream before the console's HELLO
        QVERIFY(!c.sim.endpoint().streaming());
    }

    void afterHelloOneSensorFramePerPeriod() {
        Console c;
        c.hello();
        QVERIFY(c.sim.endpoint().streaming());
        QCOMPARE(c.take<link::Hello>().size(), std::size_t{1});
        for (int i = 0; i < 50; ++i) {
            c.answer(home());
        }
        const auto frames = c.take<link::SensorFrame>();
        QCOMPARE(frames.size(), std::size_t{50});
        for (std::size_t i = 1; i < frames.size(); ++i) {
            QCOMPARE(frames[i].second.robotTimeUs - frames[i - 1].second.robotTimeUs,
                     std::uint32_t{10000});
        }
        QCOMPARE(frames.back().second.robotTimeUs, std::uint32_t{500000});
        const link::SensorFrame& s = frames.back().second;
        QVERIFY(s.servoPositions.has_value());
        QCOMPARE(s.status & ~link::ServoPositionsPresent, 0);
        QCOMPARE(c.decoder.stats().seqGaps, std::uint32_t{0});
        QCOMPARE(c.decoder.stats().crcFailures, std::uint32_t{0});
    }

    void aConsoleMayAskAnotherPeriod() {
        Console c;
        c.hello(ZMP_WIRE_VERSION_MAJOR, 20000);
        QCOMPARE(c.take<link::Hello>().front().second.periodUs, std::uint32_t{20000});
        c.sim.runPeriod();
        c.answer(home());
        const auto frames = c.take<link::SensorFrame>();
        QCOMPARE(frames[1].second.robotTimeUs - frames[0].second.robotTimeUs, std::uint32_t{20000});
        // A period that is not a whole number of physics steps is not taken.
        Console d;
        d.hello(ZMP_WIRE_VERSION_MAJOR, 2500);
        QCOMPARE(d.take<link::Hello>().front().second.periodUs, std::uint32_t{10000});
    }

    void anotherMajorVersionIsRefused() {
        Console c;
        c.hello(ZMP_WIRE_VERSION_MAJOR + 1);
        for (int i = 0; i < 5; ++i) {
            c.sim.runPeriod();
        }
        QCOMPARE(c.take<link::Hello>().size(), std::size_t{1});
        const auto errors = c.take<link::ErrorReport>();
        QCOMPARE(errors.size(), std::size_t{1});
        QCOMPARE(errors[0].second.code, link::ErrorCode::VersionMismatch);
        QCOMPARE(int(errors[0].second.detail), ZMP_WIRE_VERSION_MAJOR);
        QVERIFY(c.take<link::SensorFrame>().empty());
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::ConsoleRefused));
    }

    void heartbeatsAreAnsweredAtOnce() {
        Console c;
        c.hello();
        c.sim.runPeriod();
        const std::uint16_t seq = c.encoder.nextSeq();
        c.send(link::Heartbeat{123456, std::nullopt});
        const auto beats = c.take<link::Heartbeat>();
        QCOMPARE(beats.size(), std::size_t{1});
        QCOMPARE(beats[0].second.echoSeq, std::optional<std::uint16_t>(seq));
        QCOMPARE(beats[0].second.timeUs, std::uint32_t{10000});
        // A reply from the console needs no answer.
        c.send(link::Heartbeat{1, std::uint16_t{3}});
        QCOMPARE(c.take<link::Heartbeat>().size(), std::size_t{1});
    }

    void jointCommandsDriveTheServos() {
        Console c;
        c.hello();
        c.sim.runPeriod();
        link::JointAngles t = home();
        t[6] = 0.5;
        for (int i = 0; i < 60; ++i) {
            c.answer(t);
        }
        // The pendulum sags under its own weight by torque / stiffness (0.22 N·m / 12 N·m/rad).
        // A copy: lastSensor() returns by value (a reference into it would dangle).
        const link::JointAngles positions = *c.lastSensor().second.servoPositions;
        QVERIFY2(std::fabs(positions[6] - 0.5) < 0.03, qPrintable(QString::number(positions[6])));
        QCOMPARE(c.sim.endpoint().stats().commandsApplied, std::uint64_t{60});
    }

    void commandsBeforeHelloAreRefusedAsNotReady() {
        Console c;
        for (int i = 0; i < 3; ++i) {
            c.send(link::JointCommand{0, home()});
        }
        const auto errors = c.take<link::ErrorReport>();
        QCOMPARE(errors.size(), std::size_t{3});
        QCOMPARE(errors[0].second.code, link::ErrorCode::NotReady);
        QCOMPARE(c.sim.endpoint().stats().commandsIgnored, std::uint64_t{3});
    }

    void errorReportsAreLimitedToTenASecond() {
        Console c;
        for (int i = 0; i < 50; ++i) {
            c.send(link::JointCommand{0, home()});
        }
        QCOMPARE(c.take<link::ErrorReport>().size(), std::size_t{10});
        QCOMPARE(c.sim.endpoint().stats().errorsSuppressed, std::uint64_t{40});
        c.sim.robot().advance(1.0);
        c.send(link::JointCommand{0, home()});
        QCOMPARE(c.take<link::ErrorReport>().size(), std::size_t{11});
    }

    void outOfRangeTargetsAreClampedAndReportedOnceASecond() {
        Console c;
        c.hello();
        c.sim.runPeriod();
        link::JointAngles t = home();
        t[1] = 3.0; // the knee's limit is 2.09 rad
        for (int i = 0; i < 150; ++i) {
            c.answer(t);
        }
        auto errors = c.take<link::ErrorReport>();
        // Only the range reports count here (a knee driven to its limit may also fell the robot).
        std::erase_if(errors,
                      [](const auto& e) { return e.second.code != link::ErrorCode::OutOfRange; });
        QCOMPARE(errors.size(), std::size_t{2}); // at 0 s and at 1 s
        QCOMPARE(errors[0].second.code, link::ErrorCode::OutOfRange);
        QCOMPARE(int(errors[0].second.detail), 1);
        QVERIFY(c.sim.robot().servoTargets()[1] <= 2.09);
    }

    void holdFreezesThePostureUntilReleased() {
        Console c;
        c.hello();
        c.sim.runPeriod();
        c.send(link::Hold{link::HoldMode::Engage});
        c.sim.runPeriod();
        QVERIFY(c.lastSensor().second.has(link::HoldActive));
        QVERIFY(!c.lastSensor().second.has(link::CommandTimeout));
        link::JointAngles t = home();
        t[6] = 0.6;
        for (int i = 0; i < 30; ++i) {
            c.answer(t);
        }
        QVERIFY(std::fabs((*c.lastSensor().second.servoPositions)[6]) < 0.01); // ignored
        c.send(link::Hold{link::HoldMode::Release});
        for (int i = 0; i < 60; ++i) {
            c.answer(t);
        }
        QVERIFY(!c.lastSensor().second.has(link::HoldActive));
        QVERIFY(std::fabs((*c.lastSensor().second.servoPositions)[6] - 0.6) < 0.03);
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::HoldEngaged));
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::HoldReleased));
    }

    void theRobotsWatchdogHoldsAfterHalfASecondOfSilence() {
        Console c;
        c.hello();
        int periods = 0;
        while (!c.sim.endpoint().holdActive() && periods < 100) {
            c.sim.runPeriod();
            ++periods;
        }
        // The HELLO came at 0 s; the hold is engaged at the first period ending 500 ms later.
        QCOMPARE(periods, 50);
        const link::SensorFrame s = c.lastSensor().second;
        QVERIFY(s.has(link::HoldActive));
        QVERIFY(s.has(link::CommandTimeout));
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::CommandTimeout));
        // Coming back does not resume by itself: only a RELEASE does.
        c.answer(home());
        QVERIFY(c.lastSensor().second.has(link::HoldActive));
        c.send(link::Hold{link::HoldMode::Release});
        c.answer(home());
        QCOMPARE(c.lastSensor().second.status & ~link::ServoPositionsPresent, 0);
    }

    void aFallIsAStatusBitAndAReport() {
        Console c;
        c.hello();
        c.sim.runPeriod();
        c.sim.schedule({sim::Disturbance::Kind::Impulse, 0.2, 3.0, 0});
        for (int i = 0; i < 300 && !c.lastSensor().second.has(link::Fallen); ++i) {
            c.answer(home());
        }
        const link::SensorFrame s = c.lastSensor().second;
        QVERIFY(s.has(link::Fallen));
        QVERIFY(s.has(link::HoldActive)); // docs/protocol.md: a fall engages the hold
        const auto errors = c.take<link::ErrorReport>();
        QCOMPARE(errors.size(), std::size_t{1});
        QCOMPARE(errors[0].second.code, link::ErrorCode::Other);
        QVERIFY(QString::fromStdString(errors[0].second.text).startsWith(QStringLiteral("fell")));
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::Fell));
        // Stood up again: FALLEN clears, the hold stays until the console releases it.
        c.sim.resetRobot();
        c.answer(home());
        QVERIFY(!c.lastSensor().second.has(link::Fallen));
        QVERIFY(c.lastSensor().second.has(link::HoldActive));
    }

    void lockStepAwaitsTheAnswerToTheLastFrame() {
        Console c;
        c.hello();
        QVERIFY(!c.sim.awaitingAnswer());
        c.sim.runPeriod();
        QVERIFY(c.sim.awaitingAnswer());
        const std::uint16_t last = c.lastSensor().first;
        c.send(link::JointCommand{static_cast<std::uint16_t>(last - 1), home()});
        QVERIFY(c.sim.awaitingAnswer()); // an older frame's answer
        c.send(link::JointCommand{last, home()});
        QVERIFY(!c.sim.awaitingAnswer());
        c.sim.runPeriod();
        QVERIFY(c.sim.awaitingAnswer());
        c.send(link::Hold{link::HoldMode::Engage});
        QVERIFY(!c.sim.awaitingAnswer());
    }

    void aDroppedLinkLosesTheFramesOfItsTime() {
        Console c;
        c.hello();
        c.sim.runPeriod();
        c.sim.schedule({sim::Disturbance::Kind::LinkDrop, 0.1, 0, 0.1});
        for (int i = 0; i < 40; ++i) {
            c.answer(home());
        }
        // The drop begins with the period that starts at 0.1 s and lasts 100 ms: the frames
        // sampled at 0.11 ... 0.19 s never arrive (the one of 0.20 s does), and the console's
        // decoder sees them as a gap in the robot's sequence numbers.
        QCOMPARE(c.decoder.stats().seqGaps, std::uint32_t{9});
        QCOMPARE(c.take<link::SensorFrame>().size(), std::size_t{41 - 9});
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::LinkDropped));
        QVERIFY(c.hasEvent(sim::EndpointEvent::Kind::LinkRestored));
        QVERIFY(c.sim.endpoint().stats().bytesLostToDrops > 0);
    }

    void aSeedGivesTheSameRunByteForByte() {
        // Physics, servo and sensor models, protocol: the same seed, the same bytes on the wire.
        const auto run = [](std::uint64_t seed) {
            sim::SimulatorConfig config;
            config.robot.seed = seed;
            std::vector<std::uint8_t> wire;
            sim::Simulator s(robot::paperRobot(), config, [&wire](std::span<const std::uint8_t> b) {
                wire.insert(wire.end(), b.begin(), b.end());
            });
            link::Encoder console;
            s.write(console.encode(link::Hello{}).bytes());
            s.schedule(sim::parsePush("0.3@0.2"));
            for (int i = 0; i < 100; ++i) {
                s.runPeriod();
                s.write(console.encode(link::Heartbeat{}).bytes());
            }
            return wire;
        };
        const auto first = run(5);
        QVERIFY(first.size() > 100 * 45);
        QVERIFY(first == run(5));
        QVERIFY(first != run(6));
    }

    void scheduledDisturbancesActAtTheirTime() {
        Console c;
        c.hello();
        c.sim.schedule({sim::Disturbance::Kind::Slope, 0.3, 0.05, 0});
        c.sim.schedule({sim::Disturbance::Kind::SensorNoise, 0.1, 0.5, 0});
        for (int i = 0; i < 20; ++i) {
            c.sim.runPeriod();
        }
        QCOMPARE(c.sim.robot().slopeRad(), 0.0);
        for (int i = 0; i < 20; ++i) {
            c.sim.runPeriod();
        }
        QCOMPARE(c.sim.robot().slopeRad(), 0.05);
    }
};

QTEST_APPLESS_MAIN(TestSimEndpoint)
#include "tst_SimEndpoint.moc"
