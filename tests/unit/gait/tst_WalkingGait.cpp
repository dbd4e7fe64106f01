// The designed gait against independent facts: the boundary conditions a quintic must meet,
// forward kinematics of the joint targets (feet where the gait says, flat, the CoM on its path),
// footprints B apart, and the walk's shape (start and end at rest, feet side by side).
#include "gait/WalkingGait.h"
#include "robot/DescriptionLoader.h"
#include "robot/Kinematics.h"

#include <QtTest>

#include <cmath>

using namespace zmp;
using robot::Side;

class TestWalkingGait : public QObject {
    Q_OBJECT
private slots:
    void quinticMeetsItsBoundaryConditions() {
        const gait::Quintic q(1.0, {0.1, -0.2, 0.3}, 3.0, {0.5, 0.4, -0.1});
        const auto a = q.at(1.0);
        const auto b = q.at(3.0 - 1e-12);
        QVERIFY(std::abs(a.x - 0.1) < 1e-12 && std::abs(a.v + 0.2) < 1e-12 &&
                std::abs(a.a - 0.3) < 1e-12);
        QVERIFY(std::abs(b.x - 0.5) < 1e-9 && std::abs(b.v - 0.4) < 1e-9 &&
                std::abs(b.a + 0.1) < 1e-8);
        // Its derivative is its velocity (central difference).
        const double h = 1e-5;
        const double v = (q.at(2.0 + h).x - q.at(2.0 - h).x) / (2 * h);
        QVERIFY(std::abs(v - q.at(2.0).v) < 1e-8);
        // A line when the ends ask for one.
        const gait::Quintic line(0.0, {0.0, 0.5, 0.0}, 2.0, {1.0, 0.5, 0.0});
        QVERIFY(std::abs(line.at(0.7).x - 0.35) < 1e-12);
    }

    void targetsPutTheFeetAndCoMWhereTheGaitSays() {
        const auto description = robot::paperRobot();
        const robot::Kinematics fk(description);
        gait::WalkingGait walk(description, {});
        const gait::StepPlan plan{0.2, 2.0, 0.07};
        walk.start(0.0, plan, 4);
        int checked = 0;
        for (double t = 0.0; t < 4 * plan.stepTime(); t += 0.05) {
            const auto targets = walk.update(t);
            QVERIFY2(targets.ikReached, qPrintable(QString("t = %1").arg(t)));
            const Side support = walk.state().support;
            const robot::RobotPose pose = fk.solve(targets.joints, support);
            // In the support sole's frame: the other sole at its designed offset, flat.
            const Side other = robot::other(support);
            const auto& sole = pose.soles[robot::index(other)];
            const double dx =
                targets.soleX[robot::index(other)] - targets.soleX[robot::index(support)];
            QVERIFY2(std::abs(sole.positionM.x() - dx) < 1e-6,
                     qPrintable(QString("t = %1").arg(t)));
            QVERIFY(std::abs(sole.positionM.y() - targets.swingHeight) < 1e-6);
            QVERIFY(std::abs(sole.pitchRad) < 1e-9);
            QVERIFY(std::abs(pose.torsoPitchRad) < 1e-9); // torso upright
            const double comX = pose.comM.x() + targets.soleX[robot::index(support)];
            QVERIFY2(std::abs(comX - targets.comX) < 1e-5, qPrintable(QString("t = %1").arg(t)));
            ++checked;
        }
        QVERIFY(checked > 100);
    }

    void footprintsAreBApartAndTheWalkEndsSideBySide() {
        const auto description = robot::paperRobot();
        gait::WalkingGait walk(description, {});
        const gait::StepPlan plan{0.25, 1.8, 0.07};
        walk.start(0.0, plan, 4);
        std::vector<double> supports;
        long long last = -1;
        double maxHeight = 0;
        for (double t = 0.0; !walk.finished() && t < 20; t += 0.01) {
            const auto targets = walk.update(t);
            maxHeight = std::max(maxHeight, targets.swingHeight);
            if (walk.state().step != last && !walk.finished()) {
                last = walk.state().step;
                supports.push_back(targets.soleX[robot::index(walk.state().support)]);
                QCOMPARE(walk.state().support, last % 2 == 0 ? Side::Left : Side::Right);
            }
        }
        QVERIFY(walk.finished());
        QCOMPARE(supports.size(), std::size_t{4});
        for (std::size_t k = 1; k < supports.size(); ++k) {
            QVERIFY(std::abs(supports[k] - supports[k - 1] - 0.07) < 1e-12);
        }
        const auto end = walk.update(100.0);
        QCOMPARE(end.soleX[0], end.soleX[1]); // closing step: side by side
        QCOMPARE(end.soleX[0], 3 * 0.07);
        QVERIFY(std::abs(maxHeight - 0.015) < 1e-4);
        QCOMPARE(end.joints[robot::index(robot::JointId::Lateral)], 0.0);
    }

    void comStartsAndEndsAtRestAndMovesAtBOverT0() {
        const auto description = robot::paperRobot();
        gait::WalkingGait walk(description, {});
        const gait::StepPlan plan{0.2, 2.0, 0.07};
        walk.start(0.0, plan, 6);
        std::vector<std::pair<double, double>> com;
        for (double t = 0.0; t <= 6 * plan.stepTime() + 0.5; t += 0.01) {
            com.emplace_back(t, walk.update(t).comX);
        }
        const double v0 = (com[1].second - com[0].second) / 0.01;
        QVERIFY(std::abs(v0) < 1e-3);
        const double vEnd = (com.back().second - com[com.size() - 2].second) / 0.01;
        QVERIFY(std::abs(vEnd) < 1e-9);
        // Mid-walk (steps 2 to 3), the CoM moves at B/T0.
        const double t0 = 2 * plan.stepTime() + plan.doubleSupportTime / 2;
        const double t1 = 3 * plan.stepTime() + plan.doubleSupportTime / 2;
        const auto at = [&](double t) {
            return com[static_cast<std::size_t>(std::lround(t / 0.01))].second;
        };
        QVERIFY(std::abs((at(t1) - at(t0)) / (t1 - t0) - 0.07 / plan.stepTime()) < 1e-3);
    }

    void stopMakesTheNextStepTheClosingOne() {
        const auto description = robot::paperRobot();
        gait::WalkingGait walk(description, {});
        const gait::StepPlan plan{0.2, 1.5, 0.05};
        walk.start(0.0, plan, 0); // until stopped
        double t = 0;
        for (; walk.state().step < 2; t += 0.01) {
            walk.update(t);
        }
        walk.stop();
        for (; !walk.finished() && t < 30; t += 0.01) {
            walk.update(t);
        }
        QVERIFY(walk.finished());
        QCOMPARE(walk.state().step, 3LL);     // step 2 went on, step 3 closed the walk
        QCOMPARE(walk.standingX(), 3 * 0.05); // footprint 3: step 3 was the closing one
    }
};

QTEST_APPLESS_MAIN(TestWalkingGait)
#include "tst_WalkingGait.moc"
