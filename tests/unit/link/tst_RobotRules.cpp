// The robot's rules, once (firmware/zmp_robot.h), each against docs/protocol.md ("The robot's
// rules"), on a board of the test's own with a clock set by hand; the console is core/link's
// encoder and decoder. Where the two former robot sides disagreed (issue 16) the test states the
// rule: a sliding second for the error budget, a console of other counts refused, a period
// asked taken when the board's step allows it.
#include "link/Decoder.h"
#include "link/Encoder.h"
#include "link/WireConversion.h"

#include <zmp_robot.h>

#include <QtTest>

#include <array>
#include <string>
#include <vector>

using namespace zmp::link;

namespace {

/// A board with a clock set by hand, and the console's side of the conversation.
struct Bench {
    std::uint32_t nowMs = 0;
    std::uint16_t boardStatus = 0;
    std::vector<std::array<std::int16_t, ZMP_JOINT_COUNT>> targets;
    int holds = 0;
    std::vector<std::pair<zmp_robot_event, std::uint32_t>> events;
    Encoder encoder;
    Decoder decoder;
    std::vector<Frame> received;
    zmp_board board{};
    zmp_robot robot{};

    static Bench& of(void* c) { return *static_cast<Bench*>(c); }

    explicit Bench(std::uint32_t periodUs = 10000, bool positions = false) {
        board.context = this;
        board.status = [](void* c) {
            return of(c).boardStatus;
        };
        board.sample = [](void*, std::uint16_t forces[ZMP_SENSOR_COUNT],
                          std::int16_t pos[ZMP_JOINT_COUNT]) {
            for (int i = 0; i < ZMP_SENSOR_COUNT; ++i) {
                forces[i] = static_cast<std::uint16_t>(100 + i);
            }
            for (int j = 0; j < ZMP_JOINT_COUNT; ++j) {
                pos[j] = static_cast<std::int16_t>(j * 10);
            }
        };
        board.set_targets = [](void* c, const std::int16_t* t) {
            std::array<std::int16_t, ZMP_JOINT_COUNT> a{};
            std::copy(t, t + ZMP_JOINT_COUNT, a.begin());
            of(c).targets.push_back(a);
        };
        board.hold_posture = [](void* c) {
            ++of(c).holds;
        };
        board.uart_write = [](void* c, const std::uint8_t* b, std::size_t n) {
            of(c).decoder.feed(std::span<const std::uint8_t>(b, n),
                               [c](const Frame& f) { of(c).received.push_back(f); });
        };
        board.clock_ms = [](void* c) {
            return of(c).nowMs;
        };
        board.fall_cause = [](void*) {
            return "torso pitch 50 deg";
        };
        board.event = [](void* c, zmp_robot_event e, std::uint32_t v, const char*, std::size_t) {
            of(c).events.emplace_back(e, v);
        };
        zmp_robot_config config = defaults(periodUs, positions);
        if (zmp_robot_init(&robot, &config, &board) != 0) {
            qFatal("refused");
        }
    }
    Bench(const Bench&) = delete;
    Bench& operator=(const Bench&) = delete;

    static zmp_robot_config defaults(std::uint32_t periodUs = 10000, bool positions = false) {
        zmp_robot_config c{};
        c.robot_id = 5;
        c.period_us = periodUs;
        c.period_step_us = 1000;
        c.command_timeout_ms = 500;
        c.reports_positions = positions ? 1 : 0;
        for (int j = 0; j < ZMP_JOINT_COUNT; ++j) {
            c.min_target[j] = -10000; // +-1 rad
            c.max_target[j] = 10000;
        }
        return c;
    }

    void say(const Message& m) {
        const EncodedFrame f = encoder.encode(m);
        zmp_robot_receive(&robot, f.data.data(), f.size);
    }
    void period() { zmp_robot_period(&robot); }

    template <class T> std::vector<T> all() const {
        std::vector<T> out;
        for (const Frame& f : received) {
            if (const T* m = std::get_if<T>(&f.message)) {
                out.push_back(*m);
            }
        }
        return out;
    }
    [[nodiscard]] std::vector<ErrorReport> errors(ErrorCode code) const {
        std::vector<ErrorReport> out;
        for (const ErrorReport& e : all<ErrorReport>()) {
            if (e.code == code) {
                out.push_back(e);
            }
        }
        return out;
    }
};

Hello consoleHello(std::uint32_t periodUs = 0) {
    Hello h;
    h.role = Role::Console;
    h.periodUs = periodUs;
    return h;
}

} // namespace

class TestRobotRules : public QObject {
    Q_OBJECT
private slots:
    void aConfigurationThatCannotRunIsRefused() {
        Bench bench;
        zmp_robot r{};
        zmp_robot_config c = Bench::defaults();
        c.period_us = 10500; // not a whole number of 1 ms steps
        QCOMPARE(zmp_robot_init(&r, &c, &bench.board), -1);
        c = Bench::defaults();
        c.period_us = 2'000'000;
        QCOMPARE(zmp_robot_init(&r, &c, &bench.board), -1);
        c = Bench::defaults();
        c.min_target[3] = 20000;
        QCOMPARE(zmp_robot_init(&r, &c, &bench.board), -1);
        zmp_board noClock = bench.board;
        noClock.clock_ms = nullptr;
        c = Bench::defaults();
        QCOMPARE(zmp_robot_init(&r, &c, &noClock), -1);
    }

    void nothingStreamsBeforeHello() {
        Bench b;
        b.period();
        QVERIFY(b.received.empty());
        QVERIFY(!zmp_robot_streaming(&b.robot));
        b.say(consoleHello());
        const auto hellos = b.all<Hello>();
        QCOMPARE(hellos.size(), std::size_t{1});
        QCOMPARE(hellos[0].role, Role::Robot);
        QCOMPARE(hellos[0].robotId, 5u);
        QCOMPARE(hellos[0].periodUs, 10000u);
        QCOMPARE(int(hellos[0].sensorCount), ZMP_SENSOR_COUNT);
        QVERIFY(!hellos[0].reportsServoPositions);
        b.nowMs = 10;
        b.period();
        const auto frames = b.all<SensorFrame>();
        QCOMPARE(frames.size(), std::size_t{1});
        QCOMPARE(frames[0].robotTimeUs, 10000u); // the sampling time, from the board's clock
        QCOMPARE(frames[0].forces[7], std::uint16_t{107});
        QVERIFY(!frames[0].servoPositions); // this board does not report them
        QVERIFY(zmp_robot_awaiting_answer(&b.robot));
    }

    void servoPositionsGoOutWhenTheBoardReportsThem() {
        Bench b(10000, true);
        b.say(consoleHello());
        QVERIFY(b.all<Hello>()[0].reportsServoPositions);
        b.period();
        const auto frames = b.all<SensorFrame>();
        QVERIFY(frames[0].servoPositions);
        QCOMPARE((*frames[0].servoPositions)[6], wire::angleFromWire(60));
    }

    void aConsoleMayAskAnotherPeriodTheBoardCanRun() {
        Bench b;
        b.say(consoleHello(20000));
        QCOMPARE(b.all<Hello>().back().periodUs, 20000u);
        QCOMPARE(zmp_robot_period_us(&b.robot), 20000u);
        b.say(consoleHello(15500)); // not a whole number of the board's 1 ms steps
        QCOMPARE(b.all<Hello>().back().periodUs, 20000u);
        b.say(consoleHello(0)); // the robot's choice
        QCOMPARE(b.all<Hello>().back().periodUs, 20000u);
        b.say(consoleHello(2'000'000)); // beyond a second
        QCOMPARE(b.all<Hello>().back().periodUs, 20000u);
    }

    void anotherMajorVersionIsRefused() {
        Bench b;
        b.say(Heartbeat{});
        Hello h = consoleHello();
        h.versionMajor = ZMP_WIRE_VERSION_MAJOR + 1;
        b.say(h); // the console's second frame
        QVERIFY(!zmp_robot_streaming(&b.robot));
        QCOMPARE(b.all<Hello>().size(), std::size_t{1}); // the robot still says who it is
        const auto errors = b.all<ErrorReport>();
        QCOMPARE(errors.size(), std::size_t{1});
        QCOMPARE(errors[0].code, ErrorCode::VersionMismatch);
        QCOMPARE(errors[0].detail, std::uint8_t{ZMP_WIRE_VERSION_MAJOR});
        QCOMPARE(errors[0].refSeq, std::uint16_t{1}); // the HELLO's
        b.period();
        QVERIFY(b.all<SensorFrame>().empty());
    }

    void aConsoleOfOtherCountsIsRefused() {
        Bench b;
        Hello h = consoleHello();
        h.sensorCount = 4;
        b.say(h);
        QVERIFY(!zmp_robot_streaming(&b.robot));
        const auto errors = b.errors(ErrorCode::CountMismatch);
        QCOMPARE(errors.size(), std::size_t{1});
        QCOMPARE(errors[0].detail, std::uint8_t{0}); // the sensors
        b.period();
        QVERIFY(b.all<SensorFrame>().empty());
        h.sensorCount = ZMP_SENSOR_COUNT;
        h.jointCount = 6;
        b.say(h);
        QCOMPARE(b.errors(ErrorCode::CountMismatch).back().detail, std::uint8_t{1});
    }

    void earlyCommandsAreNotReadyAtMostTenInAnySecond() {
        Bench b;
        for (int i = 0; i < 25; ++i) {
            b.nowMs = static_cast<std::uint32_t>(900 + i); // 25 commands within 25 ms
            b.say(JointCommand{});
        }
        QVERIFY(b.targets.empty());
        QCOMPARE(b.errors(ErrorCode::NotReady).size(), std::size_t{10});
        QCOMPARE(b.robot.stats.commands_ignored, 25u);
        QCOMPARE(b.robot.stats.errors_suppressed, 15u);
        // A sliding second, not a fixed one: at 1.0 s a fixed window would start afresh.
        b.nowMs = 1000;
        b.say(JointCommand{});
        QCOMPARE(b.errors(ErrorCode::NotReady).size(), std::size_t{10});
        b.nowMs = 1900; // a second after the first report
        b.say(JointCommand{});
        QCOMPARE(b.errors(ErrorCode::NotReady).size(), std::size_t{11});
    }

    void heartbeatsAreAnsweredWithTheirSequence() {
        Bench b;
        b.say(consoleHello());
        const std::uint16_t asked = b.encoder.nextSeq();
        b.nowMs = 1234;
        b.say(Heartbeat{123, std::nullopt});
        const auto beats = b.all<Heartbeat>();
        QCOMPARE(beats.size(), std::size_t{1});
        QCOMPARE(beats[0].echoSeq, std::optional<std::uint16_t>(asked));
        QCOMPARE(beats[0].timeUs, 1'234'000u);
        b.say(Heartbeat{5, std::uint16_t{9}}); // a reply is not answered
        QCOMPARE(b.all<Heartbeat>().size(), std::size_t{1});
    }

    void targetsAreClampedToTheLimitsAndReportedOnceASecondPerJoint() {
        Bench b;
        b.say(consoleHello());
        JointAngles t{};
        t[2] = 1.5; // beyond +1 rad
        t[4] = -0.25;
        for (int i = 0; i < 30; ++i) {
            b.nowMs = static_cast<std::uint32_t>(10 * i);
            b.say(JointCommand{0, t});
        }
        QCOMPARE(b.targets.size(), std::size_t{30});
        QCOMPARE(b.targets.back()[2], std::int16_t{10000});
        QCOMPARE(b.targets.back()[4], std::int16_t{-2500});
        QCOMPARE(b.errors(ErrorCode::OutOfRange).size(), std::size_t{1});
        QCOMPARE(b.errors(ErrorCode::OutOfRange)[0].detail, std::uint8_t{2});
        b.nowMs = 1000;
        b.say(JointCommand{0, t});
        QCOMPARE(b.errors(ErrorCode::OutOfRange).size(), std::size_t{2});
    }

    void lockStepAwaitsTheAnswerToTheLastFrame() {
        Bench b;
        b.say(consoleHello());
        QVERIFY(!zmp_robot_awaiting_answer(&b.robot));
        b.period();
        const std::uint16_t last = b.received.back().seq;
        b.say(JointCommand{static_cast<std::uint16_t>(last - 1), {}});
        QVERIFY(zmp_robot_awaiting_answer(&b.robot));
        b.say(JointCommand{last, {}});
        QVERIFY(!zmp_robot_awaiting_answer(&b.robot));
        b.period();
        b.say(Hold{HoldMode::Engage});
        QVERIFY(!zmp_robot_awaiting_answer(&b.robot));
    }

    void silenceEngagesTheHoldUntilReleased() {
        Bench b;
        b.say(consoleHello());
        b.nowMs = 100;
        b.say(JointCommand{});
        QCOMPARE(b.targets.size(), std::size_t{1});
        b.nowMs = 599; // the watchdog runs with each period: 499 ms of silence
        b.period();
        QVERIFY(!zmp_robot_holding(&b.robot));
        b.nowMs = 600; // 500 ms
        b.period();
        QVERIFY(zmp_robot_holding(&b.robot) && zmp_robot_timed_out(&b.robot));
        QCOMPARE(b.holds, 1);
        const auto frames = b.all<SensorFrame>();
        QVERIFY(frames.back().has(HoldActive) && frames.back().has(CommandTimeout));
        QCOMPARE(b.events.back().first, ZMP_EVENT_COMMAND_TIMEOUT);

        b.nowMs = 700;
        b.say(JointCommand{}); // the console is back: commands are still ignored
        QCOMPARE(b.targets.size(), std::size_t{1});
        b.say(Hold{HoldMode::Release});
        QVERIFY(!zmp_robot_holding(&b.robot) && !zmp_robot_timed_out(&b.robot));
        b.say(JointCommand{});
        QCOMPARE(b.targets.size(), std::size_t{2});
        b.period();
        QVERIFY(!b.all<SensorFrame>().back().has(HoldActive));
    }

    void aFallEngagesTheHoldAndIsReportedOnce() {
        Bench b;
        b.say(consoleHello());
        b.boardStatus = ZMP_STATUS_FALLEN;
        for (int i = 0; i < 5; ++i) {
            b.period();
        }
        const auto frames = b.all<SensorFrame>();
        QVERIFY(frames.back().has(Fallen) && frames.back().has(HoldActive));
        QVERIFY(!frames.back().has(CommandTimeout));
        const auto reports = b.errors(ErrorCode::Other);
        QCOMPARE(reports.size(), std::size_t{1});
        QCOMPARE(QString::fromStdString(reports[0].text),
                 QStringLiteral("fell: torso pitch 50 deg"));
        QCOMPARE(b.holds, 1);
        b.boardStatus = 0; // stood up again: the hold stays until a RELEASE
        b.period();
        QVERIFY(!b.all<SensorFrame>().back().has(Fallen));
        QVERIFY(b.all<SensorFrame>().back().has(HoldActive));
        b.boardStatus = ZMP_STATUS_FALLEN; // a second fall is reported again
        b.period();
        QCOMPARE(b.errors(ErrorCode::Other).size(), std::size_t{2});
    }
};

QTEST_APPLESS_MAIN(TestRobotRules)
#include "tst_RobotRules.moc"
