// The per-period path allocates nothing: calibration, filter, kinematics and CoP run on storage
// made beforehand (the balance loop must not reach the allocator, which may block). Counted by
// replacing the global operator new of this test executable.
#include "robot/CenterOfPressure.h"
#include "robot/DescriptionLoader.h"
#include "robot/Kinematics.h"
#include "robot/LegInverseKinematics.h"
#include "signal/ButterworthLowPass.h"

#include <QtTest>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
} // namespace

void* operator new(std::size_t size) {
    if (counting.load()) {
        ++allocations;
    }
    if (void* p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

using namespace zmp;

class TestRobotSensingPeriod : public QObject {
    Q_OBJECT
private slots:
    void theCounterSeesAnAllocation() {
        allocations = 0;
        counting = true;
        std::vector<double>* v = new std::vector<double>(16);
        counting = false;
        delete v;
        QVERIFY(allocations.load() >= 2);
    }

    void aPeriodAllocatesNothing() {
        const robot::RobotDescription d = robot::paperRobot();
        const robot::ForceCalibration calibration(d);
        signal::ButterworthLowPass filter(2, 5, 100, robot::kSensorCount);
        const robot::Kinematics kinematics(d);
        const robot::CenterOfPressure cop(d);
        const robot::LegInverseKinematics ik(d);
        robot::SensorValues counts{};
        robot::SensorValues forces{};
        robot::SensorValues filtered{};
        robot::RobotPose pose;
        robot::CopReading reading;
        robot::JointAngles q = d.homePosture();
        double sum = 0;

        allocations = 0;
        counting = true;
        for (int period = 0; period < 1000; ++period) {
            for (std::size_t s = 0; s < robot::kSensorCount; ++s) {
                counts[s] = 200 + (period * 7 + int(s) * 13) % 300;
            }
            q[robot::index(robot::JointId::LeftHip)] = -0.15 + 0.001 * (period % 100);
            calibration.toNewtons(counts, forces);
            filter.process(forces, filtered);
            kinematics.solve(q, robot::Side::Left, pose);
            cop.estimate(filtered, cop.sideBySide(), reading);
            const robot::LegSolution leg = ik.solve(robot::Side::Right, {0.01, -0.2});
            sum += reading.copM.x() + pose.comM.x() + leg.angles.kneeRad;
        }
        counting = false;
        QCOMPARE(allocations.load(), 0L);
        QVERIFY(std::isfinite(sum));
    }
};

QTEST_APPLESS_MAIN(TestRobotSensingPeriod)
#include "tst_RobotSensingPeriod.moc"
