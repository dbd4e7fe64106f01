// How the balance correction reaches the measured ZMP on the simulated robot (issue 15): the
// step response from a correction c (split by the output stage into the torso's and the ankle's
// shares, both hips and both ankles, as core/loop/BalancePipeline commands them) to the CoP, raw
// and through the loop's Butterworth filter, standing on both feet and on the left foot alone.
// docs/controller.md ("What the twin's plant is") quotes what this prints.
//
// Oracles: the physics of a body swaying on stiff position servos, not the code under test: a
// lean backwards needs the CoP ahead of the CoM while the CoM accelerates back (the first
// response is forward); once still, the CoP is under the CoM, which moved back by about the
// lean times the CoM's height; the sway on the servos' stiffness is a resonance of a few hertz.
// The filter's phase is checked against the analog Butterworth's closed form.
#include "control/OutputStage.h"
#include "gait/WalkingGait.h"
#include "robot/CenterOfPressure.h"
#include "robot/DescriptionLoader.h"
#include "robot/ForceCalibration.h"
#include "signal/ButterworthDesign.h"
#include "signal/ButterworthLowPass.h"
#include "sim/SimulatedRobot.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

using namespace zmp;

namespace {

constexpr double kPeriod_s = 0.01; // the robot's control period (100 Hz)
constexpr double kStep_rad = 0.02; // the correction's step: small, so the feet stay flat
constexpr double kPi = std::numbers::pi;

enum class Stance { BothFeet, LeftFoot };
/// Which of the output stage's shares is commanded: both (as the loop does), or one alone.
enum class Share { Both, TorsoOnly, AnkleOnly };

struct Response {
    std::vector<double> raw_m;      ///< CoP of the pads' true forces less its baseline
    std::vector<double> filtered_m; ///< CoP of the filtered ADC readings less its baseline
    std::vector<double> com_m;      ///< the whole robot's CoM (MuJoCo's) less its baseline
};

/// The step response, sample k read (k + 1) periods after the correction was written: the
/// loop writes a command after each reading, and the robot obeys it over the next period.
Response stepResponse(Stance stance, double correction_rad, double seconds,
                      Share share = Share::Both) {
    const robot::RobotDescription d = robot::paperRobot();
    sim::SimulatedRobot robot(d);
    const gait::WalkingGait gait(d, gait::WalkingGaitDesign{});
    robot::JointAngles posture = gait.standingPosture();
    if (stance == Stance::LeftFoot) {
        // Lift the right foot about 4 cm, its sole kept level (hip + knee + ankle unchanged).
        posture[robot::index(robot::JointId::RightHip)] -= 0.25;
        posture[robot::index(robot::JointId::RightKnee)] += 0.5;
        posture[robot::index(robot::JointId::RightAnkle)] -= 0.25;
    }
    const sim::JointVector home = robot.servoTargets();
    sim::JointVector targets{};
    for (int k = 1; k <= 150; ++k) { // ease into the posture over 1.5 s
        const double u = k / 150.0;
        for (std::size_t j = 0; j < targets.size(); ++j) {
            targets[j] = home[j] + u * (posture[j] - home[j]);
        }
        robot.setTargets(targets);
        robot.advance(kPeriod_s);
    }
    robot.advance(2.0);

    const robot::ForceCalibration calibration(d);
    const robot::CenterOfPressure cop(d);
    const Eigen::Vector2d rightFromLeft(0.0, -d.hipSpacingM);
    const robot::Side support = robot::Side::Left; // on both feet: the left sole's frame too
    signal::ButterworthLowPass filter(d.sensing.filterOrder, d.sensing.filterCutoffHz,
                                      1.0 / kPeriod_s, robot::kSensorCount);
    control::OutputStageConfig config; // as BalancePipeline configures it
    config.maxCorrection_rad = 0.35;
    config.maxRate_rad_per_s = 2.0;
    config.split.torsoFraction = d.controlSplit.torsoShare;
    config.split.ankleFraction = d.controlSplit.ankleShare;
    config.split.ankleDivisor = d.controlSplit.ankleDivisor;
    control::OutputStage stage(config);

    const auto copX = [&](const robot::SensorValues& newtons) {
        robot::CopReading reading;
        cop.estimate(newtons, rightFromLeft, support, reading);
        return reading.copM.x();
    };
    const int before = 50;
    const int after = static_cast<int>(std::lround(seconds / kPeriod_s));
    std::vector<double> raw;
    std::vector<double> filtered;
    std::vector<double> com;
    bool primed = false;
    for (int k = -before; k < after; ++k) {
        const control::JointCorrection split =
            stage.apply(k >= 0 ? correction_rad : 0.0, kPeriod_s, 0.0, 0.0);
        sim::JointVector command{};
        for (std::size_t j = 0; j < command.size(); ++j) {
            command[j] = posture[j];
        }
        for (robot::Side side : {robot::Side::Left, robot::Side::Right}) {
            const robot::Leg leg = robot::leg(side);
            if (share != Share::AnkleOnly) {
                command[robot::index(leg.hip)] += split.torso_rad;
            }
            if (share != Share::TorsoOnly) {
                command[robot::index(leg.ankle)] += split.ankle_rad;
            }
        }
        robot.setTargets(command);
        robot.advance(kPeriod_s);

        const sim::RobotReading reading = robot.read();
        robot::SensorValues counts;
        robot::SensorValues newtons;
        for (std::size_t i = 0; i < counts.size(); ++i) {
            counts[i] = reading.forces[i];
        }
        calibration.toNewtons(counts, newtons);
        if (!primed) {
            filter.reset(newtons);
            primed = true;
        }
        filter.process(newtons, newtons);
        robot::SensorValues pads;
        const sim::PadForces truth = robot.padForces();
        std::copy(truth.begin(), truth.end(), pads.begin());
        raw.push_back(copX(pads));
        filtered.push_back(copX(newtons));
        com.push_back(robot.centreOfMass().x());
    }
    const auto less = [before](std::vector<double> v) {
        double base = 0;
        for (int k = 0; k < before; ++k) {
            base += v[static_cast<std::size_t>(k)];
        }
        base /= before;
        v.erase(v.begin(), v.begin() + before);
        for (double& x : v) {
            x -= base;
        }
        return v;
    };
    return {less(raw), less(filtered), less(com)};
}

/// Mean of the last `n` samples over the step: the settled gain in m/rad.
double settledGain(const std::vector<double>& y, std::size_t n, double step_rad) {
    double sum = 0;
    for (std::size_t k = y.size() - n; k < y.size(); ++k) {
        sum += y[k];
    }
    return sum / static_cast<double>(n) / step_rad;
}

/// G(f) = Σ Δy_k e^(−jωt_k) / step: the frequency response from the step response's increments
/// (they die out once the robot is still), t_k = (k + 1) periods after the command.
std::complex<double> frequencyResponse(const std::vector<double>& y, double step_rad, double f) {
    std::complex<double> g = 0;
    double previous = 0;
    for (std::size_t k = 0; k < y.size(); ++k) {
        const double t = static_cast<double>(k + 1) * kPeriod_s;
        g += (y[k] - previous) / step_rad * std::polar(1.0, -2 * kPi * f * t);
        previous = y[k];
    }
    return g;
}

struct Margin {
    double peakHz = 0;
    double peakGain = 0;    ///< |G| at the peak, m/rad
    double crossoverHz = 0; ///< lowest frequency where −G's phase reaches −180°
    double maxKp_rad_m = 0; ///< 1 / |G| there: the largest stable proportional gain
};

Margin margin(const std::vector<double>& y) {
    Margin m;
    double unwrapped = 0;
    double last = 0;
    for (int i = 1; i <= 400; ++i) {
        const double f = 0.01 * i;
        const std::complex<double> g = -frequencyResponse(y, kStep_rad, f); // c = +K e: −G
        if (f >= 0.5 && std::abs(g) > m.peakGain) {
            m.peakGain = std::abs(g);
            m.peakHz = f;
        }
        const double phase = std::arg(g);
        double d = phase - last;
        while (d > kPi) {
            d -= 2 * kPi;
        }
        while (d < -kPi) {
            d += 2 * kPi;
        }
        unwrapped += i == 1 ? phase : d;
        last = phase;
        if (m.crossoverHz == 0 && unwrapped <= -kPi) {
            m.crossoverHz = f;
            m.maxKp_rad_m = 1 / std::abs(g);
        }
    }
    return m;
}

} // namespace

class tst_CorrectionStepResponse : public QObject {
    Q_OBJECT

private slots:
    void theFirstResponseIsForward_data() {
        QTest::addColumn<int>("stance");
        QTest::addColumn<int>("share");
        for (Stance stance : {Stance::BothFeet, Stance::LeftFoot}) {
            const char* on = stance == Stance::BothFeet ? "both feet" : "left foot";
            QTest::addRow("%s, torso and ankle", on)
                << static_cast<int>(stance) << static_cast<int>(Share::Both);
            QTest::addRow("%s, torso alone", on)
                << static_cast<int>(stance) << static_cast<int>(Share::TorsoOnly);
            QTest::addRow("%s, ankle alone", on)
                << static_cast<int>(stance) << static_cast<int>(Share::AnkleOnly);
        }
    }
    // A positive correction leans the robot back; to start the CoM moving back the CoP must go
    // ahead of it first (the torso's reaction, the ankle's push on the toes).
    void theFirstResponseIsForward() {
        QFETCH(int, stance);
        QFETCH(int, share);
        const Response r =
            stepResponse(static_cast<Stance>(stance), kStep_rad, 1.0, static_cast<Share>(share));
        const double firstRaw = *std::max_element(r.raw_m.begin(), r.raw_m.begin() + 3);
        QVERIFY2(firstRaw > 1e-3, qPrintable(QString::number(firstRaw)));
        // Through the filter: forward first, the right way only after tens of milliseconds.
        const auto peak = std::max_element(r.filtered_m.begin(), r.filtered_m.begin() + 15);
        QVERIFY2(*peak > 5e-4, qPrintable(QString::number(*peak)));
        const auto back = std::find_if(peak, r.filtered_m.end(), [](double x) { return x < 0; });
        QVERIFY(back != r.filtered_m.end());
        const double rightWayAfter_s =
            static_cast<double>(back - r.filtered_m.begin() + 1) * kPeriod_s;
        qInfo("forward first: raw %.1f mm within 30 ms, filtered %.1f mm at %.0f ms; "
              "the right way after %.0f ms",
              firstRaw * 1e3, *peak * 1e3,
              static_cast<double>(peak - r.filtered_m.begin() + 1) * kPeriod_s * 1e3,
              rightWayAfter_s * 1e3);
        QVERIFY(rightWayAfter_s >= 0.04);
        QVERIFY(rightWayAfter_s <= 0.3);
    }

    void theSettledResponseIsBackward_data() { theFirstResponseIsForward_data(); }
    // Still again, the CoP is under the CoM: the lean (torso share on the hips, ankle share on
    // the ankles) moved it back by about a tenth of a metre per radian of correction.
    void theSettledResponseIsBackward() {
        QFETCH(int, stance);
        QFETCH(int, share);
        const Response r =
            stepResponse(static_cast<Stance>(stance), kStep_rad, 4.0, static_cast<Share>(share));
        const double gain = settledGain(r.filtered_m, 100, kStep_rad);
        qInfo("settled: %.3f m/rad", gain);
        // Each share alone gives part of it: the torso's lean moves less than the robot's.
        const double low = static_cast<Share>(share) == Share::Both ? 0.07 : 0.02;
        QVERIFY2(gain < -low && gain > -0.17, qPrintable(QString::number(gain)));
    }

    void aSwayModeBoundsTheGain_data() {
        QTest::addColumn<int>("stance");
        QTest::newRow("both feet") << static_cast<int>(Stance::BothFeet);
        QTest::newRow("left foot") << static_cast<int>(Stance::LeftFoot);
    }
    // The robot sways on its servos' stiffness: a resonance of a few hertz whose gain is several
    // times the static one and whose phase passes −180°, which caps a ZMP-error P controller
    // near 1 rad/m (the walks with K_p 1.5 rad/m fell, oscillating at 1.5 Hz).
    void aSwayModeBoundsTheGain() {
        QFETCH(int, stance);
        const Response r = stepResponse(static_cast<Stance>(stance), kStep_rad, 6.0);
        const double staticGain = -settledGain(r.filtered_m, 100, kStep_rad);
        const Margin m = margin(r.filtered_m);
        for (double f : {0.3, 0.45, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0}) {
            const std::complex<double> g = -frequencyResponse(r.filtered_m, kStep_rad, f);
            qInfo("%.2f Hz: |G| %.3f m/rad, phase %.0f deg", f, std::abs(g),
                  std::arg(g) * 180 / kPi);
        }
        qInfo("peak %.3f m/rad at %.2f Hz (%.1f times static %.3f); phase -180 deg at %.2f Hz, "
              "largest stable K_p %.2f rad/m",
              m.peakGain, m.peakHz, m.peakGain / staticGain, staticGain, m.crossoverHz,
              m.maxKp_rad_m);
        QVERIFY(m.peakHz > 1.0 && m.peakHz < 2.6);
        QVERIFY(m.peakGain > 4 * staticGain);
        QVERIFY(m.crossoverHz > 1.2 && m.crossoverHz < 2.6);
        QVERIFY(m.maxKp_rad_m > 0.7 && m.maxKp_rad_m < 1.5);
    }

    void theCentreOfMassSwaysLess_data() { aSwayModeBoundsTheGain_data(); }
    // The same correction seen in the CoM rather than the ZMP: the linear inverted pendulum's
    // ZMP is the CoM less its acceleration over ω_n² (docs/equations.md, symbols), so the
    // sway's acceleration, not the CoM's motion, makes the ZMP's resonance. A loop on the CoM
    // can have several times the ZMP loop's gain.
    void theCentreOfMassSwaysLess() {
        QFETCH(int, stance);
        const Response r = stepResponse(static_cast<Stance>(stance), kStep_rad, 6.0);
        const double comStatic = -settledGain(r.com_m, 100, kStep_rad);
        const Margin com = margin(r.com_m);
        const Margin zmp = margin(r.filtered_m);
        qInfo("CoM: static %.3f m/rad, peak %.3f m/rad at %.2f Hz (%.1f times static); phase "
              "-180 deg at %.2f Hz, largest stable K %.1f rad/m (ZMP: %.2f rad/m)",
              comStatic, com.peakGain, com.peakHz, com.peakGain / comStatic, com.crossoverHz,
              com.maxKp_rad_m, zmp.maxKp_rad_m);
        QVERIFY2(comStatic > 0.08 && comStatic < 0.16, qPrintable(QString::number(comStatic)));
        QVERIFY(com.peakGain < 3 * comStatic);
        QVERIFY(com.crossoverHz > zmp.crossoverHz);
        QVERIFY(com.maxKp_rad_m > 5 * zmp.maxKp_rad_m);
    }

    // The loop's 2nd-order, 5 Hz Butterworth at 100 Hz against the analog filter's phase
    // −atan2(√2 x, 1 − x²), x = f / f_c: a few degrees at the gaits' step frequencies (1/T0:
    // 0.45 Hz at 0.07 m / 2 s, 0.31 Hz at 0.12 m / 2.9 s), tens at the sway mode.
    void theFilterLagsLittleAtTheStepFrequency() {
        const robot::RobotDescription d = robot::paperRobot();
        const double fc = d.sensing.filterCutoffHz;
        const auto sections = signal::designButterworthLowPass(2, fc, 1.0 / kPeriod_s);
        for (double f : {0.31, 0.45, 1.5, 2.0}) {
            const std::complex<double> h = signal::response(sections, f, 1.0 / kPeriod_s);
            const double x = f / fc;
            const double analog = -std::atan2(std::sqrt(2.0) * x, 1 - x * x);
            qInfo("filter at %.2f Hz: %.1f deg (%.0f ms), analog %.1f deg", f,
                  std::arg(h) * 180 / kPi, -std::arg(h) / (2 * kPi * f) * 1e3, analog * 180 / kPi);
            QVERIFY(std::abs(std::arg(h) - analog) < 1.5 * kPi / 180);
        }
    }
};

QTEST_APPLESS_MAIN(tst_CorrectionStepResponse)
#include "tst_CorrectionStepResponse.moc"
