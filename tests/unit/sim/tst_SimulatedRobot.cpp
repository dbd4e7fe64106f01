// The simulated robot's physics, servo and sensor models (sim/SimulatedRobot).
// Oracles: statics (standing still, the ground carries m·g from the description, and the CoP lies
// under the centre of mass; on a slope the normal force is m·g·cos β and the CoP moves back by
// z_c·tan β), the capture point of the linear inverted pendulum for the push the robot survives,
// and the description's own servo limits. None of them comes from the code under test.
#include "sim/SimulatedRobot.h"

#include "robot/DescriptionLoader.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace zmp;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Standing {
    double totalForceN = 0; ///< mean of the summed forces
    double copXM = 0;       ///< mean CoP in the soles' frame (x)
    double comXM = 0;       ///< mean CoM relative to the soles' centre (x)
    double comZM = 0;
};

/// x of the two soles' centres in the world (MuJoCo's own geometry).
double soleCentreX(const sim::SimulatedRobot& r) {
    const mjModel& m = r.model();
    const int left = mj_name2id(&m, mjOBJ_GEOM, "left_sole");
    const int right = mj_name2id(&m, mjOBJ_GEOM, "right_sole");
    return (r.data().geom_xpos[3 * left] + r.data().geom_xpos[3 * right]) / 2;
}

/// Forces in newtons from raw counts through the description's calibration
/// (docs/robot-description.md).
double toNewtons(std::uint16_t counts, const robot::SensorCalibration& c) {
    return std::max(0.0, c.gainNPerCount * (counts - c.offsetCounts));
}

/// Averages over `periods` control periods of 10 ms; `throughSensors` reads the ADC counts.
Standing averageStanding(sim::SimulatedRobot& r, int periods, bool throughSensors) {
    const robot::RobotDescription& d = r.description();
    Standing s;
    for (int k = 0; k < periods; ++k) {
        r.advance(0.01);
        std::array<double, robot::kSensorCount> f{};
        if (throughSensors) {
            const sim::RobotReading reading = r.read();
            for (std::size_t i = 0; i < f.size(); ++i) {
                f[i] = toNewtons(reading.forces[i], d.sensors[i].calibration);
            }
        } else {
            f = r.padForces();
        }
        double sum = 0;
        double moment = 0;
        for (std::size_t i = 0; i < f.size(); ++i) {
            sum += f[i];
            moment += f[i] * d.sensors[i].positionM.x();
        }
        s.totalForceN += sum / periods;
        s.copXM += moment / sum / periods;
        s.comXM += (r.centreOfMass().x() - soleCentreX(r)) / periods;
        s.comZM += r.centreOfMass().z() / periods;
    }
    return s;
}

double weight(const robot::RobotDescription& d) {
    return d.totalMassKg() * d.gravityMS2;
}

/// The impulse that puts the capture point of the linear inverted pendulum on the line of the
/// front (or back) sensors: x_cp = x_com + v / ω, ω = sqrt(g / z_c), v = I / m.
double captureImpulse(const robot::RobotDescription& d, const Standing& s, bool forward) {
    const double omega = std::sqrt(d.gravityMS2 / s.comZM);
    const double edge = d.normalisation.xZmpM; // X_S: the sensors' x
    const double distance = forward ? edge - s.comXM : edge + s.comXM;
    return d.totalMassKg() * omega * distance;
}

bool fallsWithin(sim::SimulatedRobot& r, double seconds) {
    for (double t = 0; t < seconds; t += 0.01) {
        r.advance(0.01);
        if (r.fallen()) {
            return true;
        }
    }
    return false;
}

} // namespace

class TestSimulatedRobot : public QObject {
    Q_OBJECT
private slots:
    void modelIsTheDescribedRobot() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        const mjModel& m = r.model();
        QCOMPARE(m.nq, 10); // 3 planar root joints + 7 servos
        QCOMPARE(m.nu, 7);
        QCOMPARE(m.nsensor, 8);
        QVERIFY(std::fabs(mj_getTotalmass(&m) - d.totalMassKg()) < 1e-9);
        QCOMPARE(r.timeS(), 0.0);
        QCOMPARE(r.timestepS(), 0.001);
        // The feet touch the ground through their pads only.
        for (const char* sole : {"left_sole", "right_sole", "left_foot", "right_foot"}) {
            const int g = mj_name2id(&m, mjOBJ_GEOM, sole);
            QVERIFY2(g >= 0, sole);
            QCOMPARE(m.geom_contype[g] | m.geom_conaffinity[g], 0);
        }
    }

    void standingStillTheFeetCarryTheWeight() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        r.advance(1.0);
        const Standing truth = averageStanding(r, 100, false);
        QVERIFY2(std::fabs(truth.totalForceN / weight(d) - 1) < 0.005,
                 qPrintable(QString::number(truth.totalForceN)));
        // Through the sensor model (noise, offset drift, 10-bit ADC) and the calibration.
        const Standing read = averageStanding(r, 100, true);
        QVERIFY2(std::fabs(read.totalForceN / weight(d) - 1) < 0.02,
                 qPrintable(QString::number(read.totalForceN)));
        QVERIFY(!r.fallen());
    }

    void standingStillTheCopIsUnderTheCentreOfMass() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        r.advance(1.0);
        const Standing s = averageStanding(r, 100, true);
        const double halfFoot = d.link(robot::LinkId::LeftFoot).lengthM / 2;
        QVERIFY2(std::fabs(s.copXM) < halfFoot, qPrintable(QString::number(s.copXM)));
        QVERIFY2(std::fabs(s.copXM - s.comXM) < 0.003,
                 qPrintable(QStringLiteral("cop %1 com %2").arg(s.copXM).arg(s.comXM)));
        // The home posture stands the CoM near the paper's z_c ≈ 0.27 m (ω_n = 6.02 rad/s).
        QVERIFY(std::fabs(s.comZM - 0.27) < 0.01);
    }

    void onASlopeTheCopMovesBackByTheCentreOfMassHeight() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d, sim::SimulatedRobotConfig::ideal());
        const double slope = 5 * kDeg;
        r.setSlope(slope);
        r.advance(1.5);
        const Standing s = averageStanding(r, 100, false);
        QVERIFY(std::fabs(s.totalForceN / (weight(d) * std::cos(slope)) - 1) < 0.005);
        const double expected = s.comXM - s.comZM * std::tan(slope);
        QVERIFY2(std::fabs(s.copXM - expected) < 0.003,
                 qPrintable(QStringLiteral("cop %1 expected %2").arg(s.copXM).arg(expected)));
        QVERIFY(!r.fallen());
    }

    // The capture point of the linear inverted pendulum: half the impulse that puts it on the
    // line of the sensors is survived, twice that impulse is not.
    void aPushIsSurvivedUpToTheCapturePoint_data() {
        QTest::addColumn<bool>("forward");
        QTest::addColumn<double>("factor");
        QTest::addColumn<bool>("falls");
        QTest::addColumn<double>("timestep");
        for (const double dt : {0.001, 0.002}) {
            const QByteArray step = dt < 0.0015 ? "1 ms" : "2 ms";
            QTest::newRow("half, forward, " + step) << true << 0.5 << false << dt;
            QTest::newRow("half, backward, " + step) << false << 0.5 << false << dt;
            QTest::newRow("twice, forward, " + step) << true << 2.0 << true << dt;
            QTest::newRow("twice, backward, " + step) << false << 2.0 << true << dt;
        }
    }
    void aPushIsSurvivedUpToTheCapturePoint() {
        QFETCH(bool, forward);
        QFETCH(double, factor);
        QFETCH(bool, falls);
        QFETCH(double, timestep);
        const auto d = robot::paperRobot();
        sim::SimulatedRobotConfig config;
        config.model.timestepS = timestep;
        sim::SimulatedRobot r(d, config);
        r.advance(1.0);
        const Standing s = averageStanding(r, 20, false);
        const double impulse = factor * captureImpulse(d, s, forward);
        r.push(forward ? impulse : -impulse);
        QCOMPARE(fallsWithin(r, 3.0), falls);
        if (falls) {
            QVERIFY(r.fallCause() != sim::FallCause::None);
            QCOMPARE(r.torsoPitchRad() > 0, forward); // the way it was pushed
            return;
        }
        QVERIFY(std::fabs(r.torsoPitchRad()) < 5 * kDeg);
        const Standing after = averageStanding(r, 20, false);
        QVERIFY(std::fabs(after.totalForceN / weight(d) - 1) < 0.005);
    }

    void aSustainedForceOfTheSameImpulseMakesItFall() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        r.advance(1.0);
        const Standing s = averageStanding(r, 20, false);
        const double impulse = 2 * captureImpulse(d, s, true);
        r.pushFor(impulse / 0.05, 0.05);
        QVERIFY(fallsWithin(r, 3.0));
    }

    void resetStandsItUpAgainWithTheClockRunning() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        r.advance(0.5);
        r.push(3.0);
        QVERIFY(fallsWithin(r, 3.0));
        const double t = r.timeS();
        r.reset();
        QVERIFY(!r.fallen());
        QCOMPARE(r.timeS(), t);
        QVERIFY(!fallsWithin(r, 1.0));
    }

    void servoLimitsAreHonoured_data() {
        QTest::addColumn<double>("timestep");
        QTest::newRow("1 ms") << 0.001;
        QTest::newRow("2 ms") << 0.002;
    }
    void servoLimitsAreHonoured() {
        QFETCH(double, timestep);
        const auto d = robot::paperRobot();
        sim::SimulatedRobotConfig config;
        config.model.timestepS = timestep;
        sim::SimulatedRobot r(d, config);
        r.advance(0.5);
        const sim::JointVector start = r.jointPositions();
        // A crouch and a swing of the pendulum, as fast as the servos go.
        const sim::JointVector target{-0.3, 0.6, -0.3, -0.3, 0.6, -0.3, -1.0};
        r.setTargets(target);
        sim::JointVector peakTorque{};
        sim::JointVector peakSpeed{};
        std::array<double, robot::kJointCount> arrival{};
        arrival.fill(-1);
        const double t0 = r.timeS();
        while (r.timeS() - t0 < 2.0) {
            r.step();
            const auto torque = r.servoTorques();
            const auto speed = r.jointVelocities();
            const auto q = r.jointPositions();
            for (std::size_t j = 0; j < robot::kJointCount; ++j) {
                peakTorque[j] = std::max(peakTorque[j], std::fabs(torque[j]));
                peakSpeed[j] = std::max(peakSpeed[j], std::fabs(speed[j]));
                if (arrival[j] < 0 && std::fabs(q[j] - target[j]) < 0.02) {
                    arrival[j] = r.timeS() - t0;
                }
            }
        }
        QVERIFY(!r.fallen());
        for (std::size_t j = 0; j < robot::kJointCount; ++j) {
            const robot::Joint& joint = d.joints[j];
            const QString name =
                QString::fromUtf8(robot::name(static_cast<robot::JointId>(j)).data());
            QVERIFY2(peakTorque[j] <= joint.maxTorqueNm + 1e-9, qPrintable(name));
            // The servo loop may overshoot its top speed for a moment, never by much, ...
            QVERIFY2(peakSpeed[j] <= 1.15 * joint.maxSpeedRadS,
                     qPrintable(name + QStringLiteral(" %1").arg(peakSpeed[j])));
            // ... and it cannot cover the distance faster than its top speed allows.
            QVERIFY2(arrival[j] >= 0, qPrintable(name));
            const double distance = std::fabs(target[j] - start[j]) - 0.02;
            QVERIFY2(arrival[j] >= distance / joint.maxSpeedRadS,
                     qPrintable(name + QStringLiteral(" %1 s").arg(arrival[j])));
        }
        // The stall torque was needed: the limit was reached, not just respected.
        QVERIFY(std::fabs(peakTorque[6] - d.joint(robot::JointId::Lateral).maxTorqueNm) < 1e-9);
    }

    void targetsBeyondTheLimitsAreClamped() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        sim::JointVector target = d.homePosture();
        target[robot::index(robot::JointId::Lateral)] = 2.5; // limit 1.0
        const auto clamped = r.setTargets(target);
        QCOMPARE(clamped.count(), std::size_t{1});
        QVERIFY(clamped.test(robot::index(robot::JointId::Lateral)));
        r.advance(1.5);
        const double lateral = r.jointPositions()[robot::index(robot::JointId::Lateral)];
        const double limit = d.joint(robot::JointId::Lateral).limits.maxRad;
        QVERIFY2(std::fabs(lateral - limit) < 0.02, qPrintable(QString::number(lateral)));
    }

    void holdKeepsThePostureAndDropsPendingCommands() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobot r(d);
        r.advance(0.2);
        sim::JointVector target = d.homePosture();
        target[robot::index(robot::JointId::Lateral)] = 0.8;
        r.setTargets(target);
        r.advance(0.05);
        r.holdPosture();
        const double held = r.jointPositions()[robot::index(robot::JointId::Lateral)];
        r.advance(1.0);
        const double now = r.jointPositions()[robot::index(robot::JointId::Lateral)];
        QVERIFY2(std::fabs(now - held) < 0.05,
                 qPrintable(QStringLiteral("%1 %2").arg(held).arg(now)));
        QVERIFY(now < 0.7);
    }

    void twoMillisecondStepsStandAsWell() {
        const auto d = robot::paperRobot();
        sim::SimulatedRobotConfig c;
        c.model.timestepS = 0.002;
        sim::SimulatedRobot r(d, c);
        r.advance(1.0);
        const Standing s = averageStanding(r, 100, false);
        QVERIFY(std::fabs(s.totalForceN / weight(d) - 1) < 0.005);
        QVERIFY(std::fabs(s.copXM - s.comXM) < 0.003);
    }
};

QTEST_APPLESS_MAIN(TestSimulatedRobot)
#include "tst_SimulatedRobot.moc"
