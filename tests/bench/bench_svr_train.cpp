// Training's grid search (issue 14): the default grid (32 points of C, gamma, epsilon), 5-fold
// cross-validation, on 2,000 rows of a PD teacher's walk, on 1 worker and on 2 workers in one
// run; the counters give the wall time of each, their ratio and the longest single libsvm fit
// (what a cancel may wait for). Target: <= 60 s on 2 cores. The two runs must agree (the
// benchmark fails otherwise).
#include "control/SvrTrainer.h"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

using namespace zmp::control;

namespace {

// A walk's time series at 100 Hz: e swings with the steps (2 s a step, a few mm) with sensor
// noise, Δe its change over the period, and the PD teacher's correction (the defaults:
// K_p 0.5 rad/m, K_d 0.02 rad s/m, the derivative filtered with T = 0.02 s).
ControlSamples walkRows(int rows) {
    constexpr double dt = 0.01, kp = 0.5, kd = 0.02, t = 0.02;
    std::mt19937 random(14);
    std::normal_distribution<double> noise(0.0, 5e-4);
    ControlSamples s;
    s.features.resize(rows, 2);
    s.targets_rad.resize(rows);
    double previous = 0.0, derivative = 0.0;
    const double a = std::exp(-dt / t);
    for (int i = 0; i < rows; ++i) {
        const double time = i * dt;
        const double e = 0.006 * std::sin(std::numbers::pi * time) +
                         0.002 * std::sin(2.3 * std::numbers::pi * time) + noise(random);
        const double de = i == 0 ? 0.0 : e - previous;
        derivative = a * derivative + (1 - a) * de / dt;
        s.features(i, 0) = e;
        s.features(i, 1) = de;
        s.targets_rad(i) = kp * e + kd * derivative;
        previous = e;
    }
    s.source = "generated";
    return s;
}

struct Timed {
    TrainingResult result;
    double wall_s = 0.0;
    double longestFit_s = 0.0; // between consecutive fit reports: with 1 worker, one fit
};

Timed train(const ControlSamples& rows, int workers) {
    TrainerOptions options;
    options.grid = defaultGrid(rows);
    options.folds = 5;
    options.workers = workers;
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto last = start;
    double longest = 0.0;
    TrainingResult result = trainSvr(rows, options, [&](const TrainingProgress& p) {
        if (!p.finished) {
            const auto now = Clock::now();
            longest = std::max(longest, std::chrono::duration<double>(now - last).count());
            last = now;
        }
    });
    return {std::move(result), std::chrono::duration<double>(Clock::now() - start).count(),
            longest};
}

void BM_DefaultGrid2000Rows(benchmark::State& state) {
    const ControlSamples rows = walkRows(2000);
    for (auto _ : state) {
        const Timed one = train(rows, 1);
        const Timed two = train(rows, 2);
        for (std::size_t i = 0; i < one.result.grid.size(); ++i) {
            if (one.result.grid[i].cvMse_rad2 != two.result.grid[i].cvMse_rad2) {
                state.SkipWithError("1 and 2 workers disagree");
                return;
            }
        }
        state.counters["points"] = static_cast<double>(one.result.grid.size());
        state.counters["wall_1_worker_s"] = one.wall_s;
        state.counters["wall_2_workers_s"] = two.wall_s;
        state.counters["ratio_1_over_2"] = one.wall_s / two.wall_s;
        state.counters["longest_fit_s"] = one.longestFit_s;
        state.counters["chosen_c"] = one.result.chosen.c;
        state.counters["chosen_gamma"] = one.result.chosen.gamma;
        state.counters["cv_rmse_rad"] =
            std::sqrt(std::min_element(
                          one.result.grid.begin(), one.result.grid.end(),
                          [](const auto& x, const auto& y) { return x.cvMse_rad2 < y.cvMse_rad2; })
                          ->cvMse_rad2);
    }
}
BENCHMARK(BM_DefaultGrid2000Rows)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
