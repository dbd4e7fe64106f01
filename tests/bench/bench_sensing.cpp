// One control period's sensing (issue 4's target: ≤ 1 µs): 8 raw readings calibrated and
// low-pass filtered, the kinematics of 7 joint angles (feet placement, CoM by eq. 1), and the CoP
// in the support foot's frame. Each stage also alone, to see where the time goes.
#include "robot/CenterOfPressure.h"
#include "robot/DescriptionLoader.h"
#include "robot/Kinematics.h"
#include "signal/ButterworthLowPass.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

using namespace zmp;

namespace {

constexpr std::size_t kFrames = 256; // inputs cycle through these so that nothing is constant

struct Inputs {
    std::vector<robot::SensorValues> counts;
    std::vector<robot::JointAngles> angles;
};

Inputs makeInputs(const robot::RobotDescription& d) {
    Inputs in;
    for (std::size_t f = 0; f < kFrames; ++f) {
        const double phase = 2 * 3.141592653589793 * double(f) / double(kFrames);
        robot::SensorValues c{};
        for (std::size_t s = 0; s < robot::kSensorCount; ++s) {
            c[s] = 300 + 200 * std::sin(phase + double(s)) + double((f * 37 + s * 11) % 17);
        }
        robot::JointAngles q = d.homePosture();
        for (std::size_t j = 0; j < robot::kJointCount; ++j) {
            q[j] += 0.2 * std::sin(phase * double(j + 1));
        }
        in.counts.push_back(c);
        in.angles.push_back(q);
    }
    return in;
}

/// The period's objects, built once as the balance loop builds them.
struct Period {
    robot::RobotDescription description = robot::paperRobot();
    robot::ForceCalibration calibration{description};
    signal::ButterworthLowPass filter{description.sensing.filterOrder,
                                      description.sensing.filterCutoffHz, 100.0,
                                      robot::kSensorCount};
    robot::Kinematics kinematics{description};
    robot::CenterOfPressure cop{description};
    Inputs inputs = makeInputs(description);
    robot::SensorValues forces{};
    robot::SensorValues filtered{};
    robot::RobotPose pose;
    robot::CopReading reading;
};

void BM_SensingPeriod(benchmark::State& state) {
    Period p;
    std::size_t f = 0;
    for (auto _ : state) {
        const robot::Side support = (f / 64) % 2 == 0 ? robot::Side::Left : robot::Side::Right;
        p.calibration.toNewtons(p.inputs.counts[f], p.forces);
        p.filter.process(p.forces, p.filtered);
        p.kinematics.solve(p.inputs.angles[f], support, p.pose);
        const Eigen::Vector2d rightFromLeft(
            p.pose.soles[robot::index(robot::Side::Right)].positionM.x() -
                p.pose.soles[robot::index(robot::Side::Left)].positionM.x(),
            -p.description.hipSpacingM);
        p.cop.estimate(p.filtered, rightFromLeft, support, p.reading);
        benchmark::DoNotOptimize(p.reading);
        benchmark::DoNotOptimize(p.pose.comM);
        f = (f + 1) % kFrames;
    }
}
BENCHMARK(BM_SensingPeriod);

void BM_CalibrateAndFilter(benchmark::State& state) {
    Period p;
    std::size_t f = 0;
    for (auto _ : state) {
        p.calibration.toNewtons(p.inputs.counts[f], p.forces);
        p.filter.process(p.forces, p.filtered);
        benchmark::DoNotOptimize(p.filtered);
        f = (f + 1) % kFrames;
    }
}
BENCHMARK(BM_CalibrateAndFilter);

void BM_Kinematics(benchmark::State& state) {
    Period p;
    std::size_t f = 0;
    for (auto _ : state) {
        p.kinematics.solve(p.inputs.angles[f], robot::Side::Left, p.pose);
        benchmark::DoNotOptimize(p.pose.comM);
        f = (f + 1) % kFrames;
    }
}
BENCHMARK(BM_Kinematics);

void BM_CenterOfPressure(benchmark::State& state) {
    Period p;
    std::vector<robot::SensorValues> forces(kFrames);
    for (std::size_t f = 0; f < kFrames; ++f) {
        p.calibration.toNewtons(p.inputs.counts[f], forces[f]);
    }
    std::size_t f = 0;
    for (auto _ : state) {
        p.cop.estimate(forces[f], p.cop.sideBySide(), p.reading);
        benchmark::DoNotOptimize(p.reading);
        f = (f + 1) % kFrames;
    }
}
BENCHMARK(BM_CenterOfPressure);

} // namespace

BENCHMARK_MAIN();
