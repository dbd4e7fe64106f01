// The robot side's rules (core/link RobotEndpoint) against docs/protocol.md, on an injected
// clock: no stream before HELLO, NOT_READY for an early command and at most 10 error reports a
// second, a version mismatch refused, heartbeats answered with their sequence, the robot's
// watchdog engaging the hold after 500 ms of silence, and only HOLD RELEASE lifting it.
#include "link/Decoder.h"
#include "link/Encoder.h"
#include "link/RobotEndpoint.h"

#include <QtTest>

#include <vector>

using namespace zmp::link;

namespace {

/// The console's side of the conversation, by hand.
struct Console {
    Encoder encoder;
    Decoder decoder;
    std::vector<Frame> received;
    RobotEndpoint robot{RobotIdentity{5, 10000, false}, [this](std::span<const std::uint8_t> b) {
                            decoder.feed(b, [this](const Frame& f) { received.push_back(f); });
                        }};

    void say(const Message& m, std::int64_t nowUs) {
        robot.receive(encoder.encode(m).bytes(), nowUs);
    }

    template <class T> std::vector<T> all() const {
        std::vector<T> out;
        for (const Frame& f : received) {
            if (const T* m = std::get_if<T>(&f.message)) {
                out.push_back(*m);
            }
        }
        return out;
    }
};

} // namespace

class TestLinkRobotEndpoint : public QObject {
    Q_OBJECT
private slots:
    void nothingStreamsBeforeHello() {
        Console c;
        QVERIFY(!c.robot.sendSensorFrame(SensorFrame{}));
        QVERIFY(c.received.empty());
        c.say(Hello{}, 0);
        QVERIFY(c.robot.handshaken());
        const auto hellos = c.all<Hello>();
        QCOMPARE(hellos.size(), std::size_t{1});
        QCOMPARE(hellos[0].role, Role::Robot);
        QCOMPARE(hellos[0].robotId, 5u);
        QCOMPARE(hellos[0].periodUs, 10000u);
        QVERIFY(c.robot.sendSensorFrame(SensorFrame{}));
    }

    void earlyCommandsAreNotReadyAtMostTenTimesASecond() {
        Console c;
        int handled = 0;
        c.robot.onCommand([&](std::uint16_t, const JointCommand&) { ++handled; });
        for (int i = 0; i < 25; ++i) {
            c.say(JointCommand{}, 1000 * i); // 25 commands within 25 ms
        }
        QCOMPARE(handled, 0);
        const auto errors = c.all<ErrorReport>();
        QCOMPARE(errors.size(), std::size_t{10});
        QCOMPARE(errors[0].code, ErrorCode::NotReady);
        c.say(JointCommand{}, 1'100'000); // a second later: reported again
        QCOMPARE(c.all<ErrorReport>().size(), std::size_t{11});
    }

    void anotherMajorVersionIsRefused() {
        Console c;
        Hello h;
        h.versionMajor = 2;
        c.say(h, 0);
        QVERIFY(!c.robot.handshaken());
        QCOMPARE(c.all<Hello>().size(), std::size_t{1}); // the robot still says who it is
        const auto errors = c.all<ErrorReport>();
        QCOMPARE(errors.size(), std::size_t{1});
        QCOMPARE(errors[0].code, ErrorCode::VersionMismatch);
        QCOMPARE(errors[0].detail, std::uint8_t{1});
    }

    void heartbeatsAreAnsweredWithTheirSequence() {
        Console c;
        c.say(Hello{}, 0);
        const std::uint16_t asked = c.encoder.nextSeq();
        c.say(Heartbeat{123, std::nullopt}, 10);
        const auto beats = c.all<Heartbeat>();
        QCOMPARE(beats.size(), std::size_t{1});
        QCOMPARE(beats[0].echoSeq, std::optional<std::uint16_t>(asked));
        c.say(Heartbeat{5, std::uint16_t{9}}, 20); // a reply is not answered
        QCOMPARE(c.all<Heartbeat>().size(), std::size_t{1});
    }

    void silenceEngagesTheHoldUntilReleased() {
        Console c;
        std::vector<JointCommand> applied;
        c.robot.onCommand([&](std::uint16_t, const JointCommand& j) { applied.push_back(j); });
        c.say(Hello{}, 0);
        c.say(JointCommand{}, 100'000);
        c.robot.poll(600'000); // 500 ms after the last frame: not yet more than the timeout
        QVERIFY(!c.robot.holding());
        c.robot.poll(600'001);
        QVERIFY(c.robot.holding() && c.robot.commandTimedOut());
        c.robot.sendSensorFrame(SensorFrame{});
        const auto frames = c.all<SensorFrame>();
        QVERIFY(frames.back().has(HoldActive) && frames.back().has(CommandTimeout));
        QVERIFY(!frames.back().servoPositions); // this robot does not report them

        c.say(JointCommand{}, 700'000); // the console is back: commands are still refused
        QCOMPARE(applied.size(), std::size_t{1});
        c.say(Hold{HoldMode::Release}, 710'000);
        QVERIFY(!c.robot.holding() && !c.robot.commandTimedOut());
        c.say(JointCommand{}, 720'000);
        QCOMPARE(applied.size(), std::size_t{2});
        c.robot.sendSensorFrame(SensorFrame{});
        QVERIFY(!c.all<SensorFrame>().back().has(HoldActive));
    }
};

QTEST_APPLESS_MAIN(TestLinkRobotEndpoint)
#include "tst_LinkRobotEndpoint.moc"
