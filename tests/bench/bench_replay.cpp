// The replay cursor against issue 14's target (docs/performance.md, "Replay"): a seek in a
// one-hour session (360,000 samples at 100 Hz) takes <= 20 ms. The samples carry robot time
// stamps, so the seek is the replay's: on the robot's clock (ReplayClock, a search by halves
// over the arrival index), not on arrival time. The session is written once by
// SessionWriter (a real file), then each iteration seeks to the next of a fixed list of times
// spread over the hour (pseudo-random, far apart: no seek is served from the page in hand), and
// BM_StepBackAcrossPage steps back over a page boundary (the query of the page before, half a
// page: 2,048 samples).
#include "session/ReplayCursor.h"
#include "session/SessionReader.h"
#include "session/SessionWriter.h"

#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <random>
#include <vector>

using namespace zmp::session;

namespace {

constexpr int kHour = 360'000; // samples at 100 Hz
constexpr std::int64_t kPeriod_ns = 10'000'000;

struct HourSession {
    QTemporaryDir dir;
    std::string path;
    HourSession() {
        path = dir.filePath(QStringLiteral("hour.db")).toStdString();
        SessionWriter writer(path, {});
        std::vector<LoopSample> batch;
        batch.reserve(1000);
        for (int i = 0; i < kHour; ++i) {
            LoopSample s;
            s.period = static_cast<std::uint64_t>(i);
            s.arrival_ns = 1'000'000'000 + i * kPeriod_ns;
            s.robotTime_s = 0.01 * i;
            s.state = LoopState::Walking;
            s.step = 1 + i / 200;
            s.xZmp_m = 0.001 * (i % 47);
            batch.push_back(s);
            if (batch.size() == batch.capacity()) {
                writer.write(batch, {});
                batch.clear();
            }
        }
        writer.write(batch, {});
        writer.close("walked");
    }
};

HourSession& hour() {
    static HourSession session; // written once for every benchmark here
    return session;
}

void BM_SeekInAnHour(benchmark::State& state) {
    SessionReader reader(hour().path);
    ReplayCursor cursor(reader);
    std::mt19937 random(14);
    std::uniform_real_distribution<double> anywhere(cursor.start_s(), cursor.end_s());
    std::vector<double> times(256);
    for (double& t : times) {
        t = anywhere(random);
    }
    std::size_t k = 0;
    for (auto _ : state) {
        cursor.seek(times[k++ % times.size()]);
        benchmark::DoNotOptimize(cursor.current());
    }
    state.counters["samples"] = kHour;
}
BENCHMARK(BM_SeekInAnHour)->Unit(benchmark::kMillisecond)->Iterations(100)->Repetitions(3);

void BM_StepBackAcrossPage(benchmark::State& state) {
    SessionReader reader(hour().path);
    std::optional<ReplayCursor> cursor;
    for (auto _ : state) {
        state.PauseTiming();
        cursor.emplace(reader); // a fresh page each time
        cursor->seek(1800.0);   // the seek's page starts a quarter of it before 30 min
        for (std::size_t i = 0; i < ReplayCursor::kSeekPageSamples / 4; ++i) {
            cursor->stepBack();
        }
        state.ResumeTiming();
        benchmark::DoNotOptimize(cursor->stepBack()); // the page before is read here
    }
}
BENCHMARK(BM_StepBackAcrossPage)->Unit(benchmark::kMillisecond)->Iterations(20);

} // namespace

BENCHMARK_MAIN();
