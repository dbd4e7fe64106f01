// One (X_ZMP, X_CoM) sample: the closed form against the printed series cut after 1000 terms.
// Each benchmark also reports, as counters, its worst error against the long-double oracle of
// tests/support/tst_ReferenceOracle.h over 20001 times (docs/performance.md).
#include "tst_ReferenceOracle.h"

#include "gait/ClosedFormReference.h"
#include "gait/Reference.h"
#include "gait/SeriesReference.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

using namespace zmp::gait;

namespace {

// The paper's Fig. 3: B = 0.07, b = 0.055, T0 = 1, omega = 6.02, DSP = 20; Kurt's reference.
ReferenceParameters paper() {
    ReferenceParameters p;
    p.kind = ReferenceKind::Kurt;
    return p;
}

// 1024 times spread over four steps, visited in turn.
const std::array<double, 1024>& times() {
    static const auto ts = [] {
        std::array<double, 1024> a{};
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = -1.0 + 4.0 * static_cast<double>((i * 389) % 1024) / 1024.0 + 1.234e-4;
        }
        return a;
    }();
    return ts;
}

template <typename Evaluator>
void reportErrors(benchmark::State& state, const Evaluator& evaluate) {
    const zmp::test::ReferenceOracle oracle(0.07, 1.0, 6.02, 20.0, 0.0, 0.055);
    double zmp = 0.0;
    double com = 0.0;
    for (int i = 0; i <= 20000; ++i) {
        const double t = -1.0 + 4.0 * i / 20000.0;
        const ReferenceSample s = evaluate(t);
        zmp = std::max(zmp, static_cast<double>(std::fabs(s.zmp - oracle.zmp(t))));
        com = std::max(com, static_cast<double>(std::fabs(s.com - oracle.com(t))));
    }
    state.counters["max_err_zmp_m"] = zmp;
    state.counters["max_err_com_m"] = com;
}

template <typename Evaluator> void timeSamples(benchmark::State& state, const Evaluator& evaluate) {
    const auto& ts = times();
    std::size_t i = 0;
    for (auto _ : state) {
        ReferenceSample s = evaluate(ts[i]);
        benchmark::DoNotOptimize(s);
        i = (i + 1) & (ts.size() - 1);
    }
    state.SetItemsProcessed(state.iterations());
    reportErrors(state, evaluate);
}

void BM_ClosedForm(benchmark::State& state) {
    const ClosedFormReference closed(shapeOf(paper()));
    timeSamples(state, [&](double t) { return closed.at(t); });
}

void BM_Series1000(benchmark::State& state) {
    const SeriesReference series(shapeOf(paper()), 1000);
    timeSamples(state, [&](double t) { return series.at(t); });
}

// What a control period calls: gait instant, world and foot frames.
void BM_ReferencePoint(benchmark::State& state) {
    const Reference reference(paper());
    timeSamples(state, [&](double t) { return reference.at(t).world; });
}

} // namespace

BENCHMARK(BM_ClosedForm);
BENCHMARK(BM_Series1000);
BENCHMARK(BM_ReferencePoint);
BENCHMARK_MAIN();
