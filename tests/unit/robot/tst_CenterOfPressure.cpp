// Force calibration and the centre of pressure (section V), against statics: a load at a known
// point of a foot, shared by its four sensors as a rigid plate shares it, has its CoP there.
#include "robot/CenterOfPressure.h"
#include "robot/DescriptionLoader.h"

#include <QtTest>

using namespace zmp::robot;

namespace {

bool near(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tol = 1e-12) {
    return (a - b).norm() < tol;
}

/// A load `weight` at `point` of a foot whose sensors sit on the rectangle ±xs, ±ys: the
/// statically determinate share of each corner is bilinear in the point's position.
void loadFoot(SensorValues& forces, const RobotDescription& d, Side side, double weight,
              const Eigen::Vector2d& point) {
    for (std::size_t i = 0; i < kSensorsPerFoot; ++i) {
        const std::size_t s = index(side) * kSensorsPerFoot + i;
        const Eigen::Vector2d p = d.sensors[s].positionM;
        const double xs = std::abs(p.x());
        const double ys = std::abs(p.y());
        const double wx = (xs + std::copysign(1.0, p.x()) * point.x()) / (2 * xs);
        const double wy = (ys + std::copysign(1.0, p.y()) * point.y()) / (2 * ys);
        forces[s] = weight * wx * wy;
    }
}

} // namespace

class TestCenterOfPressure : public QObject {
    Q_OBJECT

    const RobotDescription d_ = paperRobot();
    const CenterOfPressure cop_{d_};
    const Eigen::Vector2d step_{0.07, -0.08}; // the right foot 7 cm ahead, under its hip

private slots:
    void calibrationIsLinearAboveTheOffsetAndZeroBelow() {
        RobotDescription d = d_;
        for (std::size_t i = 0; i < kSensorCount; ++i) {
            d.sensors[i].calibration = {10.0 + double(i), 0.01 * double(i + 1)};
        }
        const ForceCalibration cal(d);
        SensorValues counts{};
        for (std::size_t i = 0; i < kSensorCount; ++i) {
            counts[i] = 500;
        }
        counts[7] = 3; // below its offset of 17 counts
        SensorValues newtons{};
        cal.toNewtons(counts, newtons);
        for (std::size_t i = 0; i < 7; ++i) {
            QCOMPARE(newtons[i], 0.01 * double(i + 1) * (500 - (10.0 + double(i))));
        }
        QCOMPARE(newtons[7], 0.0);
        QCOMPARE(cal.maxCounts(), 1023.0);
        QCOMPARE(cal.toNewtons(2, 12.0), 0.01 * 3 * 0.0);
    }

    void aLoadAtAPointHasItsCopThere() {
        for (const Side side : {Side::Left, Side::Right}) {
            for (const Eigen::Vector2d& point :
                 {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.03, 0.01),
                  Eigen::Vector2d(-0.047, -0.02), Eigen::Vector2d(0.02, -0.015)}) {
                SensorValues f{};
                loadFoot(f, d_, side, 22.0, point);
                CopReading r;
                cop_.estimate(f, step_, r);
                const FootPressure& foot = r.feet[index(side)];
                QVERIFY(near(foot.copM, point));
                QVERIFY(std::abs(foot.forceN - 22.0) < 1e-12);
                QVERIFY(foot.inContact);
                QVERIFY(!r.feet[index(other(side))].inContact);
                QCOMPARE(r.loadedFoot, side);
                QCOMPARE(r.supportFoot, side);
                QCOMPARE(r.contact, side == Side::Left ? Contact::Left : Contact::Right);
                // In single support the CoP is the support foot's, in its own frame.
                QVERIFY(near(r.copM, point));
                QVERIFY(!r.lifted);
            }
        }
    }

    void leverRuleAlongTheFoot() {
        // F on the front pair, 3F on the back pair: x = X_S (F − 3F) / 4F = −X_S / 2.
        SensorValues f{};
        for (std::size_t i = 0; i < kSensorsPerFoot; ++i) {
            f[i] = d_.sensors[i].positionM.x() > 0 ? 1.0 : 3.0;
        }
        CopReading r;
        cop_.estimate(f, step_, r);
        QVERIFY(std::abs(r.feet[0].copM.x() + 0.047 / 2) < 1e-15);
    }

    void doubleSupportWeighsBothFeet() {
        SensorValues f{};
        loadFoot(f, d_, Side::Left, 10.0, {0.01, 0.0});
        loadFoot(f, d_, Side::Right, 30.0, {-0.02, 0.005});
        CopReading r;
        cop_.estimate(f, step_, r);
        QCOMPARE(r.contact, Contact::Both);
        QCOMPARE(r.loadedFoot, Side::Right);
        QVERIFY(std::abs(r.totalForceN - 40.0) < 1e-12);
        // In the left frame: (10·0.01 + 30·(0.07 − 0.02)) / 40 = 0.04 along x;
        // (30·(−0.08 + 0.005)) / 40 across. The right foot is loaded: its frame.
        const Eigen::Vector2d inLeft(0.04, 30 * (-0.08 + 0.005) / 40);
        QCOMPARE(r.supportFoot, Side::Right);
        QVERIFY(near(r.copM, inLeft - step_));
        // The gait says the left foot supports: the same point in the left frame.
        cop_.estimate(f, step_, Side::Left, r);
        QCOMPARE(r.supportFoot, Side::Left);
        QVERIFY(near(r.copM, inLeft));
    }

    void aFootInTheAirIsLeftOut() {
        // 0.5 N of noise under the right foot (threshold 1 N) must not pull the CoP.
        SensorValues f{};
        loadFoot(f, d_, Side::Left, 20.0, {0.01, 0.0});
        loadFoot(f, d_, Side::Right, 0.5, {0.04, 0.0});
        CopReading r;
        cop_.estimate(f, step_, Side::Left, r);
        QCOMPARE(r.contact, Contact::Left);
        QVERIFY(!r.feet[1].inContact);
        QVERIFY(near(r.feet[1].copM, {0, 0}));
        QVERIFY(near(r.copM, {0.01, 0.0}));
        QVERIFY(std::abs(r.totalForceN - 20.5) < 1e-12);
    }

    void neitherFootAloneUsesBoth() {
        SensorValues f{};
        loadFoot(f, d_, Side::Left, 0.6, {0.0, 0.0});
        loadFoot(f, d_, Side::Right, 0.6, {0.0, 0.0});
        CopReading r;
        cop_.estimate(f, step_, Side::Left, r);
        QCOMPARE(r.contact, Contact::None);
        QVERIFY(!r.lifted); // 1.2 N in all
        QVERIFY(near(r.copM, step_ / 2));
    }

    void liftedRobotGivesTheFootCentreAndAFlag() {
        SensorValues f{};
        f[2] = 0.3;
        f[5] = 0.2;
        CopReading r;
        cop_.estimate(f, cop_.sideBySide(), r);
        QVERIFY(r.lifted);
        QCOMPARE(r.contact, Contact::None);
        QVERIFY(near(r.copM, {0, 0}));
        QVERIFY(near(r.feet[0].copM, {0, 0}));
        QVERIFY(std::isfinite(r.copM.x()));
        cop_.estimate(SensorValues{}, cop_.sideBySide(), r); // no force at all
        QVERIFY(r.lifted);
        QVERIFY(near(r.copM, {0, 0}));
        QCOMPARE(cop_.contactThresholdN(), 1.0);
        QVERIFY(near(cop_.sideBySide(), {0, -0.08}));
    }
};

QTEST_APPLESS_MAIN(TestCenterOfPressure)
#include "tst_CenterOfPressure.moc"
