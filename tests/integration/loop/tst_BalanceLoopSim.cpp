// The balance loop against the real MuJoCo simulator, in lock-step through the whole protocol
// path (issue 8): standing holds; the paper's gaits walk 4 steps with every reference and the PD,
// SVR and no controller; an emergency stop holds within one period; a cut link goes to holding
// within the watchdog's time; a parameter edit mid-walk takes effect as its metadata says and is
// recorded as an event. Issue 12: every walk ends once, with its outcome, on every path (a fall
// or a loss while standing up, the robot's own hold), after its last step's metrics; the control
// period is the robot's.
#include "control/SvrController.h"
#include "control/SvrTrainer.h"
#include "link/MonotonicClock.h"
#include "loop/BalanceLoop.h"
#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "sim/SimTransport.h"
#include "tst_Patience.h"

#include <QSignalSpy>
#include <QtTest>

#include <cmath>
#include <optional>

using namespace zmp;
using session::LoopState;

namespace {

/// The simulator in lock-step whose console can be made to fall silent: while `muted`, what the
/// console writes never reaches the robot (as when the console's process stalls), and the robot
/// runs on its own real-time ticks.
class MutableSimTransport : public sim::SimTransport {
public:
    using sim::SimTransport::SimTransport;
    bool write(std::span<const std::uint8_t> bytes) override {
        return muted || sim::SimTransport::write(bytes);
    }
    bool muted = false;
};

struct Rig {
    explicit Rig(loop::ParameterSet parameters, std::vector<sim::Disturbance> disturbances = {},
                 sim::SimulatorConfig config = {})
        : exchange(std::make_shared<loop::ParameterExchange>(std::move(parameters)))
        , balance(robot::paperRobot(), exchange) {
        auto transport = std::make_unique<MutableSimTransport>(robot::paperRobot(), config,
                                                               sim::SimTransport::Pacing::LockStep);
        transport->setDisturbances(std::move(disturbances));
        sim = transport.get();
        balance.setTransport(std::move(transport));
        QObject::connect(&balance, &loop::BalanceLoop::eventOccurred,
                         [this](const session::SessionEvent& e) { events.push_back(e); });
        QObject::connect(&balance, &loop::BalanceLoop::stepFinished,
                         [this](int, double xn, double, qulonglong) { xnRms.push_back(xn); });
    }

    /// Connects and stands; false when it did not get there.
    bool standUp() {
        balance.connectLink();
        if (!QTest::qWaitFor([&] { return balance.state() == LoopState::Connected; },
                             zmp::test::kPatienceMs))
            return false;
        balance.stand();
        return balance.state() == LoopState::Standing;
    }

    /// Runs the event loop until the walk ends; its outcome's name ("walked", "fell", ...).
    QString walk(int steps) {
        QSignalSpy ended(&balance, &loop::BalanceLoop::walkEnded);
        balance.walk(steps);
        if (!ended.wait(zmp::test::kPatienceMs))
            return QStringLiteral("no end at all");
        return QString::fromLatin1(
            loop::machineName(ended.first().first().value<loop::WalkOutcome>()));
    }

    std::vector<session::LoopSample> drain() {
        std::vector<session::LoopSample> out;
        balance.ring().drain([&](const session::LoopSample& s) { out.push_back(s); });
        return out;
    }

    /// Connects, then stands and walks at once (as loop::WalkRun does); the walk's outcome.
    loop::WalkOutcome connectStandAndWalk(int steps) {
        QSignalSpy ended(&balance, &loop::BalanceLoop::walkEnded);
        balance.connectLink();
        if (!QTest::qWaitFor([&] { return balance.state() != LoopState::Disconnected; },
                             zmp::test::kPatienceMs))
            return loop::WalkOutcome::NoRobot;
        balance.stand();
        balance.walk(steps);
        if (!ended.wait(zmp::test::kPatienceMs))
            return loop::WalkOutcome::TimedOut; // no end at all: the fault
        return ended.first().first().value<loop::WalkOutcome>();
    }

    std::shared_ptr<loop::ParameterExchange> exchange;
    loop::BalanceLoop balance;
    MutableSimTransport* sim = nullptr;
    std::vector<session::SessionEvent> events;
    std::vector<double> xnRms;
};

loop::ParameterSet parameters(const char* reference, const char* controller, double step = 0.07,
                              double swing = 2.0) {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel())
        .withChoice(loop::param::kReference, reference)
        .withChoice(loop::param::kController, controller)
        .with(loop::param::kStepLength, step)
        .with(loop::param::kSwingTime, swing);
}

} // namespace

class TestBalanceLoopSim : public QObject {
    Q_OBJECT
private slots:
    void standingHolds() {
        Rig rig(parameters("proposed", "pd"));
        QVERIFY(rig.standUp());
        rig.drain();
        // Three seconds of robot time standing: no fall, the CoP inside the support polygon.
        QVERIFY(
            QTest::qWaitFor([&] { return rig.balance.periods() > 300; }, zmp::test::kPatienceMs));
        const auto samples = rig.drain();
        QVERIFY(samples.size() > 200);
        QCOMPARE(rig.balance.state(), LoopState::Standing);
        for (const auto& s : samples) {
            QVERIFY2(std::abs(s.xZmp_m) < 0.047, qPrintable(QString::number(s.xZmp_m)));
            QVERIFY(s.forceLeft_N + s.forceRight_N > 0.9 * 2.3 * 9.81);
        }
    }

    void walksFourStepsWithEveryReferenceAndController_data() {
        QTest::addColumn<QString>("reference");
        QTest::addColumn<QString>("controller");
        QTest::addColumn<double>("step");
        QTest::addColumn<double>("swing");
        for (const char* r : {"fixed", "kurt", "shifted", "proposed"}) {
            for (const char* c : {"pd", "none"}) {
                QTest::addRow("%s %s 0.07 m 2 s", r, c) << r << c << 0.07 << 2.0;
                QTest::addRow("%s %s 0.12 m 2.9 s", r, c) << r << c << 0.12 << 2.9;
            }
        }
    }
    void walksFourStepsWithEveryReferenceAndController() {
        QFETCH(QString, reference);
        QFETCH(QString, controller);
        QFETCH(double, step);
        QFETCH(double, swing);
        Rig rig(parameters(reference.toLatin1(), controller.toLatin1(), step, swing));
        QVERIFY(rig.standUp());
        QCOMPARE(rig.walk(4), QStringLiteral("walked"));
        QTRY_COMPARE(rig.xnRms.size(), std::size_t{4});
        QCOMPARE(rig.balance.state(), LoopState::Standing);
    }

    void svrTrainedOnThePdTeacherWalks() {
        // The paper's SVR reproduces a PD controller (section V): train one on what the PD did
        // during a walk, then walk with it.
        Rig teacher(parameters("proposed", "pd"));
        QVERIFY(teacher.standUp());
        QCOMPARE(teacher.walk(4), QStringLiteral("walked"));
        const auto samples = teacher.drain();
        std::vector<const session::LoopSample*> rows;
        for (const auto& s : samples) {
            if (s.state == LoopState::Walking)
                rows.push_back(&s);
        }
        QVERIFY(rows.size() > 500);
        control::ControlSamples data;
        data.features.resize(static_cast<Eigen::Index>(rows.size()), 2);
        data.targets_rad.resize(static_cast<Eigen::Index>(rows.size()));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            data.features(k, 0) = rows[i]->error_m;
            data.features(k, 1) = rows[i]->deltaError_m;
            data.targets_rad(k) = rows[i]->correction_rad;
        }
        control::TrainerOptions options;
        options.parameters = {10.0, 0.1 * control::targetSpread(data), 1.0};
        const auto trained = control::trainSvr(data, options);
        QVERIFY(trained.trainingRmse_rad < 0.2 * control::targetSpread(data) + 1e-4);

        Rig student(parameters("proposed", "svr"));
        student.balance.setSvr(std::make_shared<control::SvrController>(
            trained.model, trained.scaling, trained.features));
        QVERIFY(student.standUp());
        QCOMPARE(student.walk(4), QStringLiteral("walked"));
        const auto walked = student.drain();
        double moved = 0;
        for (const auto& s : walked)
            moved = std::max(moved, std::abs(s.correction_rad));
        QVERIFY(moved > 0); // the SVR did act
    }

    void emergencyStopHoldsWithinOnePeriod() {
        Rig rig(parameters("proposed", "pd"));
        QVERIFY(rig.standUp());
        rig.balance.walk(4);
        QVERIFY(QTest::qWaitFor(
            [&] {
                return rig.balance.state() == LoopState::Walking && rig.balance.periods() > 400;
            },
            zmp::test::kPatienceMs));
        const auto sentBefore = rig.balance.link()->statistics().framesSent;
        const auto periodBefore = rig.balance.periods();
        rig.balance.emergencyStop();
        QCOMPARE(rig.balance.state(), LoopState::Holding);
        // The next sensor frames are not answered with joint commands, and the robot reports
        // its hold from the first frame after the HOLD reached it.
        rig.drain();
        QVERIFY(QTest::qWaitFor([&] { return rig.balance.periods() > periodBefore + 5; },
                                zmp::test::kPatienceMs));
        const auto samples = rig.drain();
        QVERIFY(!samples.empty());
        QVERIFY(samples.front().state == LoopState::Holding);
        int firstHold = -1;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (samples[i].robotStatus & link::StatusBit::HoldActive) {
                firstHold = static_cast<int>(i);
                break;
            }
        }
        QVERIFY2(firstHold >= 0 && firstHold <= 1, qPrintable(QString::number(firstHold)));
        const auto stats = rig.balance.link()->statistics();
        QVERIFY(stats.framesSent - sentBefore <= 6); // hold and heartbeats, no commands
    }

    // A walk asked for the connection (loop::WalkRun: zmpctl walk, zmp-console --walk N) and
    // stopped while connecting never begins: the robot does not stand up or walk once its first
    // frame arrives, and the walk ends with the stop's outcome.
    void aStopWhileConnectingCancelsTheWalkAskedForTheConnection_data() {
        QTest::addColumn<bool>("emergency");
        QTest::newRow("emergency stop") << true;
        QTest::newRow("stop") << false;
    }

    void aStopWhileConnectingCancelsTheWalkAskedForTheConnection() {
        QFETCH(bool, emergency);
        Rig rig(parameters("proposed", "pd"));
        QSignalSpy ended(&rig.balance, &loop::BalanceLoop::walkEnded);
        rig.balance.walkWhenConnected(4, false);
        rig.balance.connectLink();
        if (emergency) {
            rig.balance.emergencyStop();
        } else {
            rig.balance.stop();
        }
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.first().first().value<loop::WalkOutcome>(),
                 emergency ? loop::WalkOutcome::EmergencyStop : loop::WalkOutcome::Stopped);
        // Two seconds of the robot's frames after the connection: never standing, never walking.
        QVERIFY(
            QTest::qWaitFor([&] { return rig.balance.periods() > 200; }, zmp::test::kPatienceMs));
        for (const auto& s : rig.drain()) {
            QVERIFY(s.state != LoopState::Standing && s.state != LoopState::Walking);
        }
        QVERIFY(rig.balance.state() != LoopState::Standing &&
                rig.balance.state() != LoopState::Walking);
        QCOMPARE(ended.count(), 1);
    }

    void cutLinkHoldsWithinTheWatchdogTime() {
        // A 300 ms drop of every byte, 5 s into the robot's time (mid-walk).
        sim::Disturbance drop;
        drop.kind = sim::Disturbance::Kind::LinkDrop;
        drop.atS = 5.0;
        drop.durationS = 0.3;
        Rig rig(parameters("proposed", "pd"), {drop});
        QVERIFY(rig.standUp());
        QSignalSpy ended(&rig.balance, &loop::BalanceLoop::walkEnded);
        std::int64_t lastFrameNs = 0;
        std::int64_t lostNs = 0;
        QObject::connect(rig.balance.link(), &link::Link::sensorFrameReceived,
                         [&](const link::ReceivedSensorFrame& f) { lastFrameNs = f.arrivalNs; });
        QObject::connect(rig.balance.link(), &link::Link::linkLost,
                         [&] { lostNs = link::monotonicNs(); });
        rig.balance.walk(0);
        QVERIFY(ended.wait(zmp::test::kPatienceMs));
        QCOMPARE(ended.first().first().value<loop::WalkOutcome>(), loop::WalkOutcome::LinkLost);
        QCOMPARE(rig.balance.state(), LoopState::Holding);
        const double watchdog_s =
            1e-6 * static_cast<double>(rig.balance.link()->watchdogTimeout().count());
        const double took_s = 1e-9 * static_cast<double>(lostNs - lastFrameNs);
        // Never before the watchdog's time (a robot that is there is not declared lost). How
        // soon after it depends on the machine: that is a benchmark's figure, not a test's.
        QVERIFY2(
            took_s >= watchdog_s * 0.9,
            qPrintable(QStringLiteral("%1 s for a %2 s watchdog").arg(took_s).arg(watchdog_s)));
        bool said = false;
        for (const auto& e : rig.events)
            said = said || e.text.find("link lost") != std::string::npos;
        QVERIFY(said);
    }

    // A loss shorter than the robot's own watchdog (300 ms against 500 ms) left the robot
    // obeying commands while the console said "Holding": the console's heartbeats kept the
    // robot's watchdog fed and no HOLD was sent. Once frames flow again the robot must report
    // the hold it was told, not one of its watchdog's.
    void aLostLinkThatComesBackFindsTheRobotHolding() {
        sim::Disturbance drop;
        drop.kind = sim::Disturbance::Kind::LinkDrop;
        drop.atS = 5.0;
        drop.durationS = 0.3;
        Rig rig(parameters("proposed", "pd"), {drop});
        QVERIFY(rig.standUp());
        bool restored = false;
        std::optional<std::uint16_t> statusAfter;
        QObject::connect(rig.balance.link(), &link::Link::linkRestored, [&] { restored = true; });
        QObject::connect(rig.balance.link(), &link::Link::sensorFrameReceived,
                         [&](const link::ReceivedSensorFrame& f) {
                             if (restored && !statusAfter &&
                                 f.frame.has(link::StatusBit::HoldActive)) {
                                 statusAfter = f.frame.status;
                             }
                         });
        QCOMPARE(rig.walk(0), QStringLiteral("link_lost"));
        QCOMPARE(rig.balance.state(), LoopState::Holding);
        QVERIFY2(QTest::qWaitFor([&] { return statusAfter.has_value(); }, zmp::test::kPatienceMs),
                 "the robot never reported a hold after the link came back");
        QVERIFY2(!(*statusAfter & link::StatusBit::CommandTimeout),
                 "the robot held by its own watchdog, not because the console said so");
    }

    void aFallOrALossWhileStandingUpEndsTheWalk_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("spec");
        QTest::addColumn<loop::WalkOutcome>("outcome");
        // All within the 1.5 s ramp into the standing posture, before walking begins.
        QTest::newRow("push 5@1") << "push"
                                  << "5@1" << loop::WalkOutcome::Fell;
        QTest::newRow("slope 44") << "slope"
                                  << "44" << loop::WalkOutcome::Fell;
        QTest::newRow("drop-link 1000@1") << "drop"
                                          << "1000@1" << loop::WalkOutcome::LinkLost;
    }
    void aFallOrALossWhileStandingUpEndsTheWalk() {
        QFETCH(QString, kind);
        QFETCH(QString, spec);
        QFETCH(loop::WalkOutcome, outcome);
        const std::string text = spec.toStdString();
        const sim::Disturbance d = kind == "push"    ? sim::parsePush(text)
                                   : kind == "slope" ? sim::parseSlope(text)
                                                     : sim::parseLinkDrop(text);
        Rig rig(parameters("proposed", "pd"), {d});
        const auto ended = rig.connectStandAndWalk(4);
        QCOMPARE(QString::fromLatin1(loop::machineName(ended)),
                 QString::fromLatin1(loop::machineName(outcome)));
        QVERIFY(rig.xnRms.empty()); // no step was walked
        QCOMPARE(rig.balance.state(), LoopState::Holding);
        QVERIFY(!rig.balance.walkActive());
    }

    void theRobotsOwnHoldEndsTheWalk() {
        Rig rig(parameters("proposed", "pd"));
        QVERIFY(rig.standUp());
        QSignalSpy ended(&rig.balance, &loop::BalanceLoop::walkEnded);
        rig.balance.walk(4);
        QVERIFY(QTest::qWaitFor(
            [&] {
                return rig.balance.state() == LoopState::Walking && rig.balance.periods() > 300;
            },
            zmp::test::kPatienceMs));
        // The console falls silent for longer than the robot's 500 ms command timeout; it
        // speaks again as soon as the robot says it holds by itself (and ignores commands).
        bool robotHeld = false;
        QObject::connect(rig.balance.link(), &link::Link::sensorFrameReceived,
                         [&](const link::ReceivedSensorFrame& f) {
                             if (f.frame.has(link::StatusBit::CommandTimeout)) {
                                 robotHeld = true;
                                 rig.sim->muted = false;
                             }
                         });
        rig.sim->muted = true;
        QVERIFY(ended.wait(zmp::test::kPatienceMs));
        QVERIFY(robotHeld);
        QCOMPARE(ended.first().first().value<loop::WalkOutcome>(), loop::WalkOutcome::RobotHeld);
        QCOMPARE(rig.balance.state(), LoopState::Holding);
        QVERIFY2(rig.balance.holdReason().find("holds by itself") != std::string::npos,
                 rig.balance.holdReason().c_str());
        bool recorded = false;
        for (const auto& e : rig.events) {
            recorded = recorded || (e.kind == session::SessionEvent::Kind::Robot &&
                                    e.text.find("COMMAND_TIMEOUT") != std::string::npos);
        }
        QVERIFY(recorded);
    }

    void theStepInProgressIsMeasuredBeforeTheWalkEnds() {
        Rig rig(parameters("proposed", "pd"));
        QVERIFY(rig.standUp());
        QSignalSpy ended(&rig.balance, &loop::BalanceLoop::walkEnded);
        std::size_t stepsAtEnd = 0;
        QObject::connect(&rig.balance, &loop::BalanceLoop::walkEnded,
                         [&] { stepsAtEnd = rig.xnRms.size(); });
        rig.balance.walk(4);
        QVERIFY(QTest::qWaitFor(
            [&] {
                return rig.balance.state() == LoopState::Walking && rig.balance.periods() > 400;
            },
            zmp::test::kPatienceMs));
        const std::size_t before = rig.xnRms.size();
        rig.balance.emergencyStop();
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.first().first().value<loop::WalkOutcome>(),
                 loop::WalkOutcome::EmergencyStop);
        QCOMPARE(stepsAtEnd, before + 1); // the interrupted step's indexes came first
        QTRY_VERIFY(rig.balance.periods() > 420);
        QCOMPARE(rig.xnRms.size(), before + 1); // and no other after the end
    }

    void theControlPeriodIsTheRobots() {
        sim::SimulatorConfig config;
        config.endpoint.periodUs = 20000; // a 50 Hz robot
        Rig rig(parameters("proposed", "pd"), {}, config);
        QVERIFY(rig.standUp());
        QCOMPARE(rig.balance.periodS(), 0.02);
        bool recorded = false;
        for (const auto& e : rig.events) {
            recorded = recorded || e.text.find("control period 20000 us") != std::string::npos;
        }
        QVERIFY(recorded);
        QCOMPARE(rig.walk(2), QStringLiteral("walked"));
    }

    void parameterEditsTakeEffectAsTheirMetadataSays() {
        Rig rig(parameters("proposed", "pd"));
        QVERIFY(rig.standUp());
        rig.balance.walk(5);
        QVERIFY(QTest::qWaitFor(
            [&] {
                return rig.balance.state() == LoopState::Walking && rig.balance.periods() > 300;
            },
            zmp::test::kPatienceMs));
        rig.drain();
        // A gain (at once) and the step length (at the next step boundary) in one set.
        const auto before = *rig.exchange->latest();
        rig.exchange->publish(
            before.with(loop::param::kKp, 0.7).with(loop::param::kStepLength, 0.05));
        const quint32 edited = before.version() + 2;
        QVERIFY(
            QTest::qWaitFor([&] { return rig.balance.periods() > 700; }, zmp::test::kPatienceMs));
        const auto samples = rig.drain();
        QVERIFY(!samples.empty());
        const int stepAtEdit = samples.front().step;
        bool sawNew = false;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (samples[i].parameterVersion == edited && !sawNew) {
                sawNew = true;
                // Wholly in force only from the first period of a new step.
                QVERIFY(i > 0);
                QCOMPARE(samples[i].step, samples[i - 1].step + 1);
                QVERIFY(samples[i].step > stepAtEdit);
            }
        }
        QVERIFY(sawNew);
        bool deferred = false;
        bool applied = false;
        for (const auto& e : rig.events) {
            if (e.kind != session::SessionEvent::Kind::Parameter)
                continue;
            deferred = deferred || (e.text.find("at the next step") != std::string::npos &&
                                    e.text.find("step-length") != std::string::npos);
            applied = applied || e.text.find("kp = 0.7") != std::string::npos;
        }
        QVERIFY(deferred);
        QVERIFY(applied);
    }
};

QTEST_MAIN(TestBalanceLoopSim)
#include "tst_BalanceLoopSim.moc"
