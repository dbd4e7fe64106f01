// The live plots' replot (issue 13, Performance): all four plots redrawn with a 60 s window at
// 100 Hz, offscreen, through the console's data path (loop samples appended to a SampleHistory,
// read in place by ChannelSeries, LivePlots::refresh and a synchronous paint of the widget).
// The samples are a real walk of the simulated robot (lock-step MuJoCo), repeated to fill the
// console's whole 10 min history. Target: <= 5 ms per replot. Run by scripts/bench.
#include "widgets/LivePlots.h"
#include "widgets/SampleHistory.h"

#include "tst_SimulatedWalk.h"

#include <QApplication>
#include <benchmark/benchmark.h>

#include <cstdlib>

using namespace zmp;

namespace {

/// A 10 min history at 100 Hz from `walk`'s samples, repeated one after the other.
struct Recorded {
    std::vector<session::LoopSample> samples;
    double period_s = 0.01;
    std::size_t next = 0;
    double time_s = 0;

    session::LoopSample nextSample() {
        session::LoopSample s = samples[next % samples.size()];
        ++next;
        time_s += period_s;
        s.robotTime_s = time_s;
        return s;
    }
};

Recorded& recorded() {
    static Recorded r = [] {
        Recorded out;
        out.samples = test::walkSimulatedRobot(24).samples;
        if (out.samples.size() < 2) {
            std::fprintf(stderr, "bench_plots: the simulated walk gave no samples\n");
            std::exit(1);
        }
        return out;
    }();
    return r;
}

void replot(benchmark::State& state, double window_s) {
    Recorded& data = recorded();
    widgets::SampleHistory history;
    while (history.size() < history.capacity()) {
        history.append(data.nextSample());
    }
    widgets::LivePlots plots(history, robot::paperRobot().normalisation);
    plots.setTimeWindow(window_s);
    plots.resize(1040, 620); // the central area of a 1366x768 screen beside the docks
    plots.show();
    QCoreApplication::processEvents();
    for (auto _ : state) {
        history.append(data.nextSample()); // one new sample: the plots have something to show
        plots.refresh();
        plots.repaint(); // the paint itself, now, rather than at the next event loop pass
    }
    state.counters["replots"] = static_cast<double>(plots.replots());
    state.counters["shown_samples"] = window_s * 100.0;
}

void BM_ReplotAll60s(benchmark::State& state) {
    replot(state, 60.0);
}
void BM_ReplotAll10min(benchmark::State& state) {
    replot(state, 600.0);
}

} // namespace

BENCHMARK(BM_ReplotAll60s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReplotAll10min)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
