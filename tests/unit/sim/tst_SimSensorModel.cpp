// The force-sensor and servo models (sim/SensorModel, sim/ServoModel).
// Oracles: the statistics of the configured noise (a sample's standard deviation against the
// configured one, with the ADC's quantisation variance of 1/12 count²), the calibration's
// transfer counts = N / gain + offset, the ADC's range, and the definitions of the servo's
// delay, resolution, deadband and top speed.
#include "sim/SensorModel.h"
#include "sim/ServoModel.h"

#include "robot/DescriptionLoader.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace zmp;

namespace {

sim::SensorConfig quiet() {
    sim::SensorConfig c;
    c.noiseN = 0;
    c.vibrationNPerRadS = 0;
    c.offsetSpreadCounts = 0;
    c.extraNoiseN = 0;
    return c;
}

struct Moments {
    double mean = 0;
    double sd = 0;
};

/// Mean and standard deviation of channel 0 over `n` readings.
Moments channelZero(sim::SensorModel& model, const sim::PadForces& f, double speed, int n) {
    double sum = 0;
    double sum2 = 0;
    for (int i = 0; i < n; ++i) {
        const double c = model.sample(f, speed)[0];
        sum += c;
        sum2 += c * c;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(sum2 / n - mean * mean)};
}

/// A servo with only the imperfections asked for.
sim::ServoModel servoWith(double delayS, double resolutionRad, double deadbandRad) {
    sim::ServoConfig c;
    c.commandDelayS = delayS;
    c.resolutionRad = resolutionRad;
    c.deadbandRad = deadbandRad;
    return sim::ServoModel(robot::paperRobot(), c, sim::ModelOptions{});
}

sim::PadForces uniformForces(double n) {
    sim::PadForces f{};
    f.fill(n);
    return f;
}

} // namespace

class TestSimSensorModel : public QObject {
    Q_OBJECT
private slots:
    void withoutNoiseTheReadingIsTheCalibrationsTransfer() {
        const auto d = robot::paperRobot();
        sim::SensorModel model(d, quiet(), 1);
        const auto c = d.sensors[0].calibration;
        // 3 N at 0.02 N/count over an offset of 12 counts: 162 counts.
        QCOMPARE(int(model.sample(uniformForces(3.0), 0)[0]),
                 int(std::lround(3.0 / c.gainNPerCount + c.offsetCounts)));
        QCOMPARE(int(model.sample(uniformForces(0.0), 0)[0]), int(c.offsetCounts));
    }

    void theAdcClampsToItsRange() {
        const auto d = robot::paperRobot();
        sim::SensorModel model(d, quiet(), 1);
        QCOMPARE(int(model.sample(uniformForces(1000.0), 0)[3]), int(d.sensing.maxCounts()));
        QCOMPARE(int(model.sample(uniformForces(-5.0), 0)[3]), 0);
    }

    void theSameSeedGivesTheSameReadings() {
        const auto d = robot::paperRobot();
        sim::SensorConfig c;
        c.noiseN = 0.2;
        sim::SensorModel a(d, c, 42);
        sim::SensorModel b(d, c, 42);
        sim::SensorModel other(d, c, 43);
        int differences = 0;
        for (int i = 0; i < 200; ++i) {
            const auto ra = a.sample(uniformForces(2.5), 1.0);
            QCOMPARE(ra, b.sample(uniformForces(2.5), 1.0));
            differences += ra != other.sample(uniformForces(2.5), 1.0) ? 1 : 0;
        }
        QVERIFY(differences > 150);
        QCOMPARE(a.offsetDriftCounts(), b.offsetDriftCounts());
        QVERIFY(a.offsetDriftCounts() != other.offsetDriftCounts());
    }

    void whiteNoiseHasItsStandardDeviation() {
        const auto d = robot::paperRobot();
        sim::SensorConfig c = quiet();
        c.noiseN = 0.1; // 5 counts at 0.02 N/count
        sim::SensorModel model(d, c, 7);
        const Moments m = channelZero(model, uniformForces(5.0), 0, 40000);
        const double expectedSd = std::sqrt(25.0 + 1.0 / 12);
        QVERIFY2(std::fabs(m.sd / expectedSd - 1) < 0.03, qPrintable(QString::number(m.sd)));
        QVERIFY2(std::fabs(m.mean - 262.0) < 0.15, qPrintable(QString::number(m.mean)));
    }

    void vibrationGrowsWithTheJointSpeeds() {
        const auto d = robot::paperRobot();
        sim::SensorConfig c = quiet();
        c.noiseN = 0.04;
        c.vibrationNPerRadS = 0.03;
        sim::SensorModel model(d, c, 9);
        const double gain = d.sensors[0].calibration.gainNPerCount;
        // Independent sources: variances add. 10 rad/s of joint speed: 0.3 N of vibration.
        const Moments still = channelZero(model, uniformForces(5.0), 0, 40000);
        const Moments moving = channelZero(model, uniformForces(5.0), 10, 40000);
        const double stillSd = std::sqrt(std::pow(0.04 / gain, 2) + 1.0 / 12);
        const double movingSd = std::sqrt((0.04 * 0.04 + 0.3 * 0.3) / (gain * gain) + 1.0 / 12);
        QVERIFY2(std::fabs(still.sd / stillSd - 1) < 0.03, qPrintable(QString::number(still.sd)));
        QVERIFY2(std::fabs(moving.sd / movingSd - 1) < 0.03,
                 qPrintable(QString::number(moving.sd)));
    }

    void extraNoiseAddsToTheRest() {
        const auto d = robot::paperRobot();
        sim::SensorConfig c = quiet();
        c.noiseN = 0.06;
        sim::SensorModel model(d, c, 11);
        model.setExtraNoise(0.08);
        const double gain = d.sensors[0].calibration.gainNPerCount;
        const Moments m = channelZero(model, uniformForces(5.0), 0, 40000);
        const double expected = std::sqrt((0.06 * 0.06 + 0.08 * 0.08) / (gain * gain) + 1.0 / 12);
        QVERIFY2(std::fabs(m.sd / expected - 1) < 0.03, qPrintable(QString::number(m.sd)));
    }

    void offsetsDriftWithinTheirSpread() {
        const auto d = robot::paperRobot();
        sim::SensorConfig c = quiet();
        c.offsetSpreadCounts = 4;
        sim::SensorModel model(d, c, 5);
        double spread = 0;
        for (const double o : model.offsetDriftCounts()) {
            QVERIFY(std::fabs(o) <= 4);
            spread = std::max(spread, std::fabs(o));
        }
        QVERIFY(spread > 0.5); // eight draws in ±4 do not all fall near 0
        // The reading of a load shows the drift: counts − ideal ≈ drift, rounded.
        const auto counts = model.sample(uniformForces(2.0), 0);
        for (std::size_t i = 0; i < counts.size(); ++i) {
            const double ideal = 2.0 / d.sensors[i].calibration.gainNPerCount +
                                 d.sensors[i].calibration.offsetCounts;
            QVERIFY(std::fabs(counts[i] - ideal - model.offsetDriftCounts()[i]) <= 0.5);
        }
    }

    // ---- servos ----

    void servoTargetsWaitForTheCommandDelay() {
        sim::ServoModel servo = servoWith(0.004, 0, 0);
        const auto home = robot::paperRobot().homePosture();
        sim::JointVector t = home;
        t[6] = 0.5;
        servo.command(t, 1.000);
        servo.controls(1.003, home);
        QCOMPARE(servo.targets()[6], home[6]);
        servo.controls(1.004, home);
        QCOMPARE(servo.targets()[6], 0.5);
    }

    void servoTargetsAreQuantised() {
        sim::ServoModel servo = servoWith(0, 0.002, 0);
        const auto home = robot::paperRobot().homePosture();
        sim::JointVector t = home;
        t[6] = 0.1234;
        servo.command(t, 0);
        servo.controls(0, home);
        QCOMPARE(servo.targets()[6], 0.124);
    }

    void servoDoesNotPushInsideItsDeadband() {
        sim::ServoModel servo = servoWith(0, 0, 0.01);
        sim::JointVector q = robot::paperRobot().homePosture();
        q[6] = servo.targets()[6] + 0.006; // inside the band: ctrl = q, no torque
        QCOMPARE(servo.controls(0, q)[6], q[6]);
        q[6] = servo.targets()[6] + 0.03; // outside: the error less the band
        QVERIFY(std::fabs(servo.controls(0, q)[6] - (q[6] - 0.02)) < 1e-12);
    }

    void servoSetPointMovesAtTopSpeed() {
        const auto d = robot::paperRobot();
        sim::ServoModel servo = servoWith(0, 0, 0);
        sim::JointVector q = d.homePosture();
        servo.controls(0, q);
        sim::JointVector t = q;
        t[6] = 1.0;
        servo.command(t, 0);
        // The joint keeps up with its set-point: it may move 4 rad/s × 1 ms per step.
        for (int i = 1; i <= 100; ++i) {
            servo.controls(i * 0.001, q);
            q[6] = servo.setPoints()[6];
        }
        const double top = d.joint(robot::JointId::Lateral).maxSpeedRadS;
        QVERIFY(std::fabs(servo.setPoints()[6] - top * 0.1) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestSimSensorModel)
#include "tst_SimSensorModel.moc"
