// One control period of the balance loop's computation (issue 8): BalancePipeline::step while
// walking (sensing, gait by inverse kinematics, reference, controller, output stage), without
// the link and the threads around it, against the sensing alone measured in the same run, to
// set the ~60-90 us frame-to-command latency seen over a pseudo-terminal (scripts/bench-walk)
// against what the computation itself takes.
#include "loop/ActiveParameters.h"
#include "loop/BalanceParameters.h"
#include "loop/BalancePipeline.h"
#include "robot/DescriptionLoader.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace zmp;

namespace {

void walkPeriods(benchmark::State& state, const char* controller) {
    const robot::RobotDescription robot = robot::paperRobot();
    auto model = loop::makeBalanceParameterModel();
    auto set = std::make_shared<const loop::ParameterSet>(
        loop::ParameterSet::defaults(model).withChoice(loop::param::kController, controller));
    loop::ActiveParameters active(set);
    loop::BalancePipeline pipeline(robot, 0.01);
    pipeline.configure(active);
    loop::PeriodInput in;
    in.servoPositions = robot.homePosture();
    pipeline.beginStanding(0.0, *in.servoPositions, 0.0);
    pipeline.startWalk(0.0, 0); // until stopped: the walk never runs out
    session::LoopSample sample;
    robot::JointAngles command{};
    long long period = 0;
    for (auto _ : state) {
        // Forces that move like a walk's (the CoP sweeps the feet), so no branch is constant.
        const double phase = 0.01 * static_cast<double>(period);
        for (std::size_t s = 0; s < in.forceCounts.size(); ++s) {
            in.forceCounts[s] = static_cast<std::uint16_t>(
                2000 + 1500 * std::sin(2.5 * phase + static_cast<double>(s)));
        }
        in.robotTime_s = phase;
        ++period;
        pipeline.step(in, true, sample, command);
        benchmark::DoNotOptimize(command);
    }
    state.counters["periods"] = static_cast<double>(period);
}

void BM_PipelineWalkingPd(benchmark::State& state) {
    walkPeriods(state, "pd");
}
void BM_PipelineWalkingNone(benchmark::State& state) {
    walkPeriods(state, "none");
}

} // namespace

BENCHMARK(BM_PipelineWalkingPd);
BENCHMARK(BM_PipelineWalkingNone);
BENCHMARK_MAIN();
