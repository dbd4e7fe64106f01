// The gait from file against independent facts: an analytic cycle (pure sines) read back at
// known phases and times, every kind of malformed file refused with its line and column, the
// step length by forward kinematics equal to B, the walk starting and ending at the standing
// posture, the support foot switching at phase 0 and 0.5, and the swing no higher than the
// designed gait's clearance.
#include "gait/GaitCycle.h"
#include "gait/RecordedGait.h"
#include "robot/DescriptionLoader.h"
#include "robot/Kinematics.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <sstream>

using namespace zmp;
using robot::JointId;
using robot::Side;

namespace {

constexpr double kPi = std::numbers::pi;
const char* kHeader = "t_s,hip_left_deg,knee_left_deg,ankle_left_deg,hip_right_deg,knee_right_deg,"
                      "ankle_right_deg\n";

/// Amplitude (deg) and offset of each joint's sine in the analytic cycle.
constexpr std::array<double, 6> kAmplitude = {20, 25, 10, 20, 25, 10};
constexpr std::array<double, 6> kOffset = {-10, 20, 0, -10, 20, 0};
/// Each sine's phase (rad): the hips as −cos, flexed most (negative) at their heel strike.
constexpr std::array<double, 6> kStart = {-kPi / 2, 0, 0, -kPi / 2, 0, 0};

double sineDeg(std::size_t j, double phase) {
    const double shift = j >= 3 ? 0.5 : 0.0; // the right leg half a cycle behind
    return kOffset[j] + kAmplitude[j] * std::sin(2 * kPi * (phase - shift) + kStart[j]);
}

/// Pure sines over a cycle of `period` s, `rows` rows, the last repeating the first.
std::string sineCycle(int rows, double period = 1.2) {
    std::ostringstream out;
    out.precision(12);
    out << "# an analytic cycle\n" << kHeader;
    for (int i = 0; i < rows; ++i) {
        const double phase = static_cast<double>(i) / (rows - 1);
        out << 0.5 + period * phase;
        for (std::size_t j = 0; j < 6; ++j)
            out << ',' << sineDeg(j, phase);
        out << '\n';
    }
    return out.str();
}

QString failure(const std::string& text) {
    try {
        gait::GaitCycle::parse(text, "bad.csv");
    } catch (const gait::GaitFileError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestRecordedGait : public QObject {
    Q_OBJECT
private slots:
    void readsAnAnalyticCycle() {
        const auto cycle = gait::GaitCycle::parse(sineCycle(121), "sines.csv");
        QCOMPARE(cycle.rows(), std::size_t{121});
        QVERIFY(std::abs(cycle.recordedPeriod_s() - 1.2) < 1e-12);
        for (double phase : {0.0, 0.013, 0.25, 0.5, 0.777, 0.999, 1.25, -0.3}) {
            const auto q = cycle.at(phase);
            for (std::size_t j = 0; j < 6; ++j) {
                const double expected = sineDeg(j, phase) * kPi / 180;
                QVERIFY2(std::abs(q[j] - expected) < 1e-6,
                         qPrintable(QString("phase %1 joint %2").arg(phase).arg(j)));
            }
        }
        // The mean of a sine over its period is its offset.
        for (std::size_t j = 0; j < 6; ++j)
            QVERIFY(std::abs(cycle.mean()[j] - kOffset[j] * kPi / 180) < 1e-9);
    }

    void columnOrderIsFreeAndExtraColumnsIgnored() {
        const std::string text = "phase,note_x,ankle_right_deg,knee_right_deg,hip_right_deg,"
                                 "ankle_left_deg,knee_left_deg,hip_left_deg\n";
        std::string rows;
        for (int i = 0; i < 10; ++i) {
            const double p = i / 10.0;
            rows += std::to_string(p) + ",7,3,2,1," + std::to_string(10 * p) + ",5,4\n";
        }
        const auto cycle = gait::GaitCycle::parse(text + rows, "order.csv");
        const auto q = cycle.at(0.3);
        QVERIFY(std::abs(q[robot::index(JointId::LeftHip)] - 4 * kPi / 180) < 1e-12);
        QVERIFY(std::abs(q[robot::index(JointId::RightAnkle)] - 3 * kPi / 180) < 1e-12);
        QVERIFY(std::abs(q[robot::index(JointId::LeftAnkle)] - 3 * kPi / 180) < 1e-9);
    }

    void malformedFilesAreRefusedWithLineAndColumn_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        const std::string good = sineCycle(20);
        const auto replaceLine = [&](int line, const std::string& with) {
            std::istringstream in(good);
            std::string out;
            std::string l;
            for (int n = 1; std::getline(in, l); ++n)
                out += (n == line ? with : l) + "\n";
            return QString::fromStdString(out);
        };
        QTest::newRow("missing column")
            << QString::fromStdString(std::string("t_s,hip_left_deg,knee_left_deg\n0,1,2\n"))
            << "bad.csv:1, column 'ankle_left_deg': missing";
        QTest::newRow("no time column")
            << QString("hip_left_deg,knee_left_deg\n") << "bad.csv:1: the header has no time";
        QTest::newRow("not a number") << replaceLine(5, "0.9,1,2,abc,4,5,6")
                                      << "bad.csv:5, column 'ankle_left_deg': not a number";
        QTest::newRow("nan") << replaceLine(6, "0.95,nan,2,3,4,5,6")
                             << "bad.csv:6, column 'hip_left_deg': not a finite number";
        QTest::newRow("time not increasing") << replaceLine(7, "0.1,1,2,3,4,5,6")
                                             << "bad.csv:7, column 't_s': 0.1 does not come after";
        QTest::newRow("beyond 180") << replaceLine(8, "1.01,1,2,3,4,190,6")
                                    << "bad.csv:8, column 'knee_right_deg': 190 deg is beyond";
        QTest::newRow("too few rows")
            << QString::fromStdString(std::string(kHeader) + "0,1,2,3,4,5,6\n1,1,2,3,4,5,6\n")
            << "only 2 data rows: a cycle needs at least 8";
        QTest::newRow("fields") << replaceLine(9, "1.1,1,2") << "bad.csv:9: 3 fields";
        QTest::newRow("seam") << replaceLine(22, "1.7,1,2,3,4,5,6")
                              << "bad.csv:22, column 'hip_left_deg': 1 deg where the cycle ends";
    }
    void malformedFilesAreRefusedWithLineAndColumn() {
        QFETCH(QString, text);
        QFETCH(QString, message);
        const QString got = failure(text.toStdString());
        QVERIFY2(got.contains(message), qPrintable(got));
    }

    void phaseRunsAtHalfTheStepRate_data() {
        QTest::addColumn<double>("swing");
        QTest::newRow("2 s") << 2.0;
        QTest::newRow("2.9 s") << 2.9;
    }
    void phaseRunsAtHalfTheStepRate() {
        // One cycle = two steps of T0 = T_ds + T_s: at time t the pattern is the cycle at
        // phase t / (2 T0), i.e. standing + g (sine − offset); the steps begin at k T0 and the
        // swing foot is down in double support and up in single support.
        QFETCH(double, swing);
        const auto description = robot::paperRobot();
        auto cycle = std::make_shared<const gait::GaitCycle>(
            gait::GaitCycle::parse(sineCycle(241), "sines.csv"));
        gait::RecordedGait walk(description, cycle);
        const gait::StepPlan plan{0.2, swing, 0.05};
        const double g = walk.scaleFor(plan.stepLength);
        const double t0 = plan.stepTime();
        walk.start(0.0, plan, 6);
        int checked = 0;
        for (int n = 0; n * 0.01 < 5 * t0; ++n) {
            const double t = n * 0.01;
            const auto targets = walk.update(t);
            const auto& s = walk.state();
            QCOMPARE(s.step, static_cast<long long>(std::floor(t / t0 + 1e-9)));
            if (s.doubleSupport)
                QCOMPARE(targets.swingHeight, 0.0);
            else if (s.timeInStep > plan.doubleSupportTime + 1e-6)
                QVERIFY(targets.swingHeight > 0);
            const double inStep = t - static_cast<double>(s.step) * t0;
            if (std::abs(inStep - plan.doubleSupportTime) > 1e-6)
                QCOMPARE(s.doubleSupport, inStep < plan.doubleSupportTime);
            const auto q = walk.pattern(s.step * 0.5 + s.timeInStep / (2 * t0), g);
            for (JointId j :
                 {JointId::LeftHip, JointId::LeftKnee, JointId::RightHip, JointId::RightKnee}) {
                const std::size_t i = robot::index(j);
                const double expected = walk.standingPosture()[i] +
                                        g * (sineDeg(i, t / (2 * t0)) - kOffset[i]) * kPi / 180;
                QVERIFY2(std::abs(q[i] - expected) < 1e-6, qPrintable(QString("t %1").arg(t)));
            }
            ++checked;
        }
        QVERIFY(checked > 400);
    }

    void amplitudeScaleMakesTheStepB() {
        const auto description = robot::paperRobot();
        const robot::Kinematics fk(description);
        auto cycle = std::make_shared<const gait::GaitCycle>(
            gait::GaitCycle::read(ZMP_SOURCE_DIR "/resources/gait/human-like-cycle.csv"));
        gait::RecordedGait walk(description, cycle);
        for (double b : {0.04, 0.07}) {
            const double g = walk.scaleFor(b);
            // Forward kinematics of the pattern, standing on the left foot: the right sole is B
            // behind it at phase 0 (left heel strike).
            const robot::RobotPose pose = fk.solve(walk.pattern(0.0, g), Side::Left);
            QVERIFY2(std::abs(-pose.soles[robot::index(Side::Right)].positionM.x() - b) < 1e-6,
                     qPrintable(QString::number(pose.soles[1].positionM.x())));
            QVERIFY(std::abs(pose.soles[robot::index(Side::Right)].pitchRad) < 1e-9);
        }
        // Far beyond the legs' reach: refused, saying why.
        try {
            walk.scaleFor(0.3);
            QFAIL("a 0.3 m step was accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains("0.3 m step"), e.what());
        }
    }

    void swingFootNoHigherThanTheClearance() {
        // The paper's second gait (B 0.12 m, T_s 2.9 s, DSP 20: T_ds = T0 / 10): by forward
        // kinematics of the targets, the swinging sole's centre never rises above the designed
        // gait's clearance but to keep a pitched sole's toe or heel above the ground, and that
        // toe or heel never goes below it. Following the person's lift instead, the sole rose
        // to 7 cm, pitched 0.6 rad, and the simulated robot fell (docs/gait.md).
        const auto description = robot::paperRobot();
        const robot::Kinematics fk(description);
        const double clearance = gait::WalkingGaitDesign{}.clearance;
        const double halfFoot = description.link(robot::LinkId::LeftFoot).lengthM / 2;
        auto cycle = std::make_shared<const gait::GaitCycle>(
            gait::GaitCycle::read(ZMP_SOURCE_DIR "/resources/gait/human-like-cycle.csv"));
        gait::RecordedGait walk(description, cycle);
        const gait::StepPlan plan{2.9 / 9, 2.9, 0.12};
        walk.start(0.0, plan, 4);
        double highest = 0;
        int swinging = 0;
        for (double t = 0; !walk.finished() && t < 30; t += 0.01) {
            const auto targets = walk.update(t);
            const auto& s = walk.state();
            if (walk.finished() || s.doubleSupport)
                continue;
            const robot::RobotPose pose = fk.solve(targets.joints, s.support);
            const robot::PlanarPose& sole = pose.soles[robot::index(robot::other(s.support))];
            const double corner = halfFoot * std::abs(std::sin(sole.pitchRad));
            // Where the legs cannot reach the targets (the swing foot far behind, the leg
            // stretched: ikReached false) the sole ends up to ~2 mm off them; checked where they
            // can.
            QVERIFY2(!targets.ikReached || sole.positionM.y() <= std::max(clearance, corner) + 1e-6,
                     qPrintable(QString("t %1: %2 m, pitch %3 rad")
                                    .arg(t)
                                    .arg(sole.positionM.y())
                                    .arg(sole.pitchRad)));
            QVERIFY2(sole.positionM.y() - corner > -1e-6, qPrintable(QString("t %1").arg(t)));
            highest = std::max(highest, sole.positionM.y());
            ++swinging;
        }
        QVERIFY(walk.finished());
        QVERIFY(swinging > 4 * 250);
        QVERIFY(highest > 0.9 * clearance); // it does swing
    }

    void startsAndEndsStandingAndSwitchesSupportAtHalfCycles() {
        const auto description = robot::paperRobot();
        const robot::Kinematics fk(description);
        auto cycle = std::make_shared<const gait::GaitCycle>(
            gait::GaitCycle::read(ZMP_SOURCE_DIR "/resources/gait/human-like-cycle.csv"));
        gait::RecordedGait walk(description, cycle);
        const gait::StepPlan plan{0.22, 2.0, 0.07};
        walk.start(0.0, plan, 4);
        const auto first = walk.update(0.0);
        for (std::size_t j = 0; j < 6; ++j)
            QVERIFY2(std::abs(first.joints[j] - walk.standingPosture()[j]) <
                         1e-4, // the CoM solved to 1e-7 m
                     qPrintable(
                         QString("%1 vs %2").arg(first.joints[j]).arg(walk.standingPosture()[j])));
        std::vector<double> footprints;
        long long last = -1;
        double t = 0;
        for (; !walk.finished() && t < 30; t += 0.01) {
            const auto targets = walk.update(t);
            const auto& s = walk.state();
            if (walk.finished())
                break;
            // Phase of the step's start: k / 2; support left on even steps (phase 0), right on
            // odd ones (phase 0.5).
            if (s.step != last) {
                last = s.step;
                QCOMPARE(s.support, s.step % 2 == 0 ? Side::Left : Side::Right);
                footprints.push_back(targets.soleX[robot::index(s.support)]);
            }
            // The support sole flat on the ground, the other where the targets say.
            const robot::RobotPose pose = fk.solve(targets.joints, s.support);
            const Side other = robot::other(s.support);
            const double dx =
                targets.soleX[robot::index(other)] - targets.soleX[robot::index(s.support)];
            QVERIFY2(std::abs(pose.soles[robot::index(other)].positionM.x() - dx) < 1e-6,
                     qPrintable(QString("t %1").arg(t)));
            QVERIFY(pose.soles[robot::index(other)].positionM.y() > -1e-6); // never below ground
            QVERIFY(std::abs(pose.torsoPitchRad) < 1e-9);
        }
        QVERIFY(walk.finished());
        QCOMPARE(footprints.size(), std::size_t{4});
        for (std::size_t k = 2; k < footprints.size(); ++k)
            QVERIFY(std::abs(footprints[k] - footprints[k - 1] - 0.07) < 1e-6);
        const auto end = walk.update(t + 1);
        QCOMPARE(end.soleX[0], end.soleX[1]);
        for (std::size_t j = 0; j < robot::kJointCount; ++j)
            QVERIFY(std::abs(end.joints[j] - walk.standingPosture()[j]) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestRecordedGait)
#include "tst_RecordedGait.moc"
