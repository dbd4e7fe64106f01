// The recorder against the balance loop's needs (docs/performance.md, "Session recorder"):
// - what one record() call costs the loop's thread, beside a bare vector push_back;
// - how many samples a second the recorder sustains end to end (queue, writer thread, SQLite
//   commits, file closed), beside SessionWriter writing the same rows directly;
// - how long listing a folder of 1,000 closed sessions takes (listSessions: metadata only;
//   target <= 1 s, issue 14).
// The loop records one sample a period at 100 Hz; the counters give the headroom as a ratio.
#include "session/Recorder.h"
#include "session/SessionCatalog.h"
#include "session/SessionWriter.h"

#include <QFile>

#include <QCoreApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <thread>
#include <vector>

#include <time.h>

using namespace zmp::session;

namespace {

constexpr double kLoopRate_Hz = 100;
constexpr int kCalls = 200'000;     // record() calls timed
constexpr int kBurst = 1000;        // calls between two takes of the queue by the writer
constexpr int kSustained = 100'000; // samples written end to end per iteration

LoopSample sample(std::uint64_t period) {
    LoopSample s;
    s.period = period;
    s.arrival_ns = static_cast<std::int64_t>(period) * 10'000'000;
    s.state = LoopState::Walking;
    s.step = static_cast<int>(period / 200);
    s.xZmp_m = 0.001 * static_cast<double>(period % 47);
    s.thetaTorso_rad = 0.01;
    return s;
}

std::string fileIn(const QTemporaryDir& dir) {
    return dir.filePath(QStringLiteral("bench.db")).toStdString();
}

// The producer's cost in the steady state of a real walk: record() while the writer thread
// drains and commits behind it, the queue's vectors already grown (the writer hands them back
// emptied). Every kBurst calls the clock stops until the writer has taken the queue, so that the
// queue stays as short as at 100 Hz instead of growing without end.
void BM_RecordCall(benchmark::State& state) {
    QTemporaryDir dir;
    Recorder recorder;
    Recorder::Options options;
    options.flushInterval = std::chrono::milliseconds(1);
    recorder.open(fileIn(dir), {}, options);
    const LoopSample s = sample(1);
    const auto waitForTheWriter = [&recorder] {
        while (recorder.stats().pending != 0) {
            std::this_thread::yield();
        }
    };
    for (int warm = 0; warm < 3 * kBurst; ++warm) { // grow both of the queue's vectors
        recorder.record(s);
        if (warm % kBurst == kBurst - 1) {
            waitForTheWriter();
        }
    }
    int inBurst = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(recorder.record(s));
        if (++inBurst == kBurst) {
            state.PauseTiming();
            waitForTheWriter();
            inBurst = 0;
            state.ResumeTiming();
        }
    }
    // Calls a second over 100 Hz: how many times one call fits in a 10 ms period.
    state.counters["headroom_vs_100Hz"] = benchmark::Counter(
        static_cast<double>(state.iterations()) / kLoopRate_Hz, benchmark::Counter::kIsRate);
    const auto expected = static_cast<std::uint64_t>(state.iterations() + 3 * kBurst);
    if (!recorder.close() || recorder.stats().samplesWritten != expected) {
        state.SkipWithError("the recorder lost samples");
    }
}
BENCHMARK(BM_RecordCall)->Iterations(kCalls)->Repetitions(3);

// The reference for BM_RecordCall: the same copy into a vector that is already grown, no lock,
// no thread behind it, emptied every kBurst calls as the writer empties the queue.
void BM_PushBackReference(benchmark::State& state) {
    std::vector<LoopSample> rows;
    rows.reserve(kBurst);
    const LoopSample s = sample(1);
    for (auto _ : state) {
        rows.push_back(s);
        benchmark::ClobberMemory();
        if (rows.size() == kBurst) {
            state.PauseTiming();
            rows.clear();
            state.ResumeTiming();
        }
    }
    benchmark::DoNotOptimize(rows.data());
}
BENCHMARK(BM_PushBackReference)->Iterations(kCalls)->Repetitions(3);

// CPU time of the whole process (every thread: the producer's and the recorder's), in seconds.
double processCpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// End to end: kSustained samples recorded as fast as the producer can, then close(), which
// returns once every one is committed and the file is closed. `samples_per_cpu_s`: the samples
// over the CPU time of both threads from the first record() to close()'s return (the figure
// issue 14's target is about: what a core sustains, whatever else the machine runs).
void BM_RecorderSustained(benchmark::State& state) {
    double cpu_s = 0;
    for (auto _ : state) {
        state.PauseTiming();
        QTemporaryDir dir;
        Recorder recorder;
        recorder.open(fileIn(dir), {});
        state.ResumeTiming();
        const double cpuBefore = processCpu_s();
        for (int i = 0; i < kSustained; ++i) {
            recorder.record(sample(static_cast<std::uint64_t>(i)));
        }
        const bool ok = recorder.close();
        cpu_s += processCpu_s() - cpuBefore;
        state.PauseTiming();
        if (!ok || recorder.stats().samplesWritten != kSustained) {
            state.SkipWithError("the recorder lost samples");
        }
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * kSustained);
    state.counters["headroom_vs_100Hz"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * kSustained / kLoopRate_Hz,
                           benchmark::Counter::kIsRate);
    state.counters["samples_per_cpu_s"] =
        static_cast<double>(state.iterations()) * kSustained / cpu_s;
}
BENCHMARK(BM_RecorderSustained)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The reference for BM_RecorderSustained: SessionWriter alone, the same rows in batches of 10
// (100 ms at 100 Hz) on this thread, no queue.
void BM_WriterDirect(benchmark::State& state) {
    const auto batch = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) {
        state.PauseTiming();
        QTemporaryDir dir;
        SessionWriter writer(fileIn(dir), {});
        std::vector<LoopSample> rows;
        state.ResumeTiming();
        for (int i = 0; i < kSustained; ++i) {
            rows.push_back(sample(static_cast<std::uint64_t>(i)));
            if (rows.size() == batch) {
                writer.write(rows, {});
                rows.clear();
            }
        }
        writer.write(rows, {});
        writer.close();
    }
    state.SetItemsProcessed(state.iterations() * kSustained);
}
BENCHMARK(BM_WriterDirect)
    ->Arg(10)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// A folder of kListed closed sessions of 500 samples each (copies of one), listed whole.
constexpr int kListed = 1000;

void BM_ListSessions(benchmark::State& state) {
    QTemporaryDir dir;
    const QString first = dir.filePath(QStringLiteral("session-0000.db"));
    {
        SessionWriter writer(first.toStdString(), {});
        std::vector<LoopSample> rows;
        for (int i = 0; i < 500; ++i) {
            rows.push_back(sample(static_cast<std::uint64_t>(i)));
        }
        writer.write(rows, {});
        writer.close("walked");
    }
    for (int i = 1; i < kListed; ++i) {
        QFile::copy(first,
                    dir.filePath(QStringLiteral("session-%1.db").arg(i, 4, 10, QLatin1Char('0'))));
    }
    for (auto _ : state) {
        const auto entries = listSessions(dir.path().toStdString());
        if (entries.size() != kListed || !entries.back().summary) {
            state.SkipWithError("the listing is incomplete");
        }
        benchmark::DoNotOptimize(entries.data());
    }
    state.SetItemsProcessed(state.iterations() * kListed);
}
BENCHMARK(BM_ListSessions)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv); // the recorder's thread runs a Qt event loop
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
