// The human gait (issue 15) against independent facts: in single support at full amplitude
// the hip stands over the support foot where the recorded cycle's posture, scaled (standing +
// g·(recorded − mean), computed here from the cycle's own rows), puts it by forward
// kinematics, so the body is where the pattern puts it and not on the designed CoM path; the gait's
// CoM is its posture's (forward kinematics); the body never jumps, at step boundaries either; the
// walk starts and ends standing.
#include "gait/GaitCycle.h"
#include "gait/HumanGait.h"
#include "gait/RecordedGait.h"
#include "robot/DescriptionLoader.h"
#include "robot/Kinematics.h"

#include <QtTest>

#include <cmath>

using namespace zmp;
using robot::JointId;
using robot::Side;

namespace {

std::shared_ptr<const gait::GaitCycle> humanCycle() {
    return std::make_shared<const gait::GaitCycle>(
        gait::GaitCycle::read(ZMP_SOURCE_DIR "/resources/" + gait::kHumanCycleResource.string()));
}

} // namespace

class TestHumanGait : public QObject {
    Q_OBJECT
private slots:
    void supportLegPlaysThePattern_data() {
        QTest::addColumn<double>("stepLength");
        QTest::addColumn<double>("swing");
        QTest::newRow("0.07 m, 2 s") << 0.07 << 2.0;
        QTest::newRow("0.12 m, 2.9 s") << 0.12 << 2.9;
    }
    void supportLegPlaysThePattern() {
        QFETCH(double, stepLength);
        QFETCH(double, swing);
        const auto description = robot::paperRobot();
        const robot::Kinematics fk(description);
        const auto cycle = humanCycle();
        gait::HumanGait walk(description, cycle);
        gait::RecordedGait designedBody(description, cycle);
        const gait::StepPlan plan{swing / 9, swing, stepLength};
        const double g = walk.scaleFor(stepLength);
        walk.start(0.0, plan, 4);
        designedBody.start(0.0, plan, 4);
        double farthestFromDesigned = 0;
        int checked = 0;
        for (double t = 0; !walk.finished() && t < 40; t += 0.01) {
            const auto targets = walk.update(t);
            const auto other = designedBody.update(t);
            const auto& s = walk.state();
            if (walk.finished() || s.doubleSupport || s.step == 0 || s.closing) {
                continue; // the amplitude ramps in step 0 and in the closing step
            }
            const double phase =
                0.5 * static_cast<double>(s.step) + s.timeInStep / (2 * plan.stepTime());
            // The pattern's posture, from the cycle's rows: hips and knees standing + g·(recorded
            // − mean), ankles keeping the soles flat under the upright torso.
            const auto recorded = cycle->at(phase);
            robot::JointAngles pattern = walk.standingPosture();
            for (Side side : {Side::Left, Side::Right}) {
                const robot::Leg leg = robot::leg(side);
                for (JointId j : {leg.hip, leg.knee}) {
                    const std::size_t i = robot::index(j);
                    pattern[i] = walk.standingPosture()[i] + g * (recorded[i] - cycle->mean()[i]);
                }
                pattern[robot::index(leg.ankle)] =
                    -(pattern[robot::index(leg.hip)] + pattern[robot::index(leg.knee)]);
            }
            // The hip stands over the support foot where the pattern puts it (its height blends
            // from the previous support leg's over the step; its x is the pattern's).
            const auto torso = robot::index(robot::LinkId::Torso);
            const double patternHip = fk.solve(pattern, s.support).links[torso].positionM.x();
            const double hip = fk.solve(targets.joints, s.support).links[torso].positionM.x();
            QVERIFY2(
                std::abs(hip - patternHip) < 1e-6,
                qPrintable(
                    QString("t %1: hip %2 m, the pattern's %3 m").arg(t).arg(hip).arg(patternHip)));
            // The CoM it reports is its posture's, standing on the support foot's footprint.
            const robot::RobotPose pose = fk.solve(targets.joints, s.support);
            const double comX = targets.soleX[robot::index(s.support)] + pose.comM.x();
            QVERIFY2(std::abs(targets.comX - comX) < 1e-6, qPrintable(QString("t %1").arg(t)));
            farthestFromDesigned = std::max(farthestFromDesigned, std::abs(comX - other.comX));
            ++checked;
        }
        QVERIFY(walk.finished());
        QVERIFY(checked > 2 * 150);
        // Not the designed path: somewhere the CoM is over a millimetre off it.
        QVERIFY2(farthestFromDesigned > 1e-3, qPrintable(QString::number(farthestFromDesigned)));
    }

    void bodyNeverJumpsAndTheWalkEndsStanding() {
        const auto description = robot::paperRobot();
        const robot::Kinematics fk(description);
        gait::HumanGait walk(description, humanCycle());
        const gait::StepPlan plan{0.22, 2.0, 0.07};
        walk.start(0.0, plan, 4);
        const auto first = walk.update(0.0);
        for (std::size_t j = 0; j < 6; ++j) {
            QVERIFY(std::abs(first.joints[j] - walk.standingPosture()[j]) < 1e-6);
        }
        double lastHip = NAN;
        double t = 0;
        for (; !walk.finished() && t < 30; t += 0.01) {
            const auto targets = walk.update(t);
            if (walk.finished()) {
                break;
            }
            const Side support = walk.state().support;
            const robot::RobotPose pose = fk.solve(targets.joints, support);
            // The hip (the torso's origin) in the world, from the support foot's footprint.
            const double hip = targets.soleX[robot::index(support)] +
                               pose.links[robot::index(robot::LinkId::Torso)].positionM.x();
            if (!std::isnan(lastHip)) {
                // 10 ms at a few cm/s: a millimetre is a jump.
                QVERIFY2(std::abs(hip - lastHip) < 1e-3,
                         qPrintable(QString("t %1: %2 m").arg(t).arg(hip - lastHip)));
            }
            lastHip = hip;
            QVERIFY(std::abs(pose.torsoPitchRad) < 1e-9); // upright
        }
        QVERIFY(walk.finished());
        const auto end = walk.update(t + 1);
        QCOMPARE(end.soleX[0], end.soleX[1]);
        QVERIFY(std::abs(end.soleX[0] - 3 * 0.07) < 1e-6); // four steps, the last one closing
    }

    void describesItself() {
        gait::HumanGait walk(robot::paperRobot(), humanCycle());
        QVERIFY(QString::fromStdString(walk.describe()).startsWith("human gait from "));
        QCOMPARE(walk.body(), gait::BodyMotion::Pattern);
    }
};

QTEST_APPLESS_MAIN(TestHumanGait)
#include "tst_HumanGait.moc"
