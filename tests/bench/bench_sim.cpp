// The simulated robot's costs (docs/performance.md, "Simulator"): the physics step at 1 and 2 ms,
// the sensor model, one control period of physics alone, and the fast mode's real-time factor
// with the whole protocol path: in-process (the robot's encoder and decoder, the console's
// decoder and encoder, in one thread) and over a real pseudo-terminal (SimServer on its own
// thread, the console in this one; its CPU column is both threads'). Ratios within one run say
// what the protocol costs. x_real_time is simulated seconds per second: of CPU time, except
// over the pseudo-terminal, where it is of wall time.
#include "sim/PtyPort.h"
#include "sim/SensorModel.h"
#include "sim/SimServer.h"
#include "sim/Simulator.h"

#include "link/Decoder.h"
#include "link/Encoder.h"

#include "robot/DescriptionLoader.h"

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <optional>
#include <thread>

using namespace zmp;

namespace {

constexpr double kPeriodS = 0.01; // 100 Hz control

sim::SimulatorConfig configFor(double timestepS) {
    sim::SimulatorConfig c;
    c.robot.model.timestepS = timestepS;
    return c;
}

double timestepOf(const benchmark::State& state) {
    return static_cast<double>(state.range(0)) * 1e-3;
}

/// Simulated seconds per second of wall time: the real-time factor.
void realTimeFactor(benchmark::State& state, double simulatedPerIteration) {
    state.counters["x_real_time"] =
        benchmark::Counter(simulatedPerIteration, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PhysicsStep(benchmark::State& state) {
    sim::SimulatedRobot robot(robot::paperRobot(), configFor(timestepOf(state)).robot);
    robot.advance(0.5);
    for (auto _ : state) {
        robot.step();
    }
    realTimeFactor(state, timestepOf(state));
}
BENCHMARK(BM_PhysicsStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_PhysicsPeriod(benchmark::State& state) {
    sim::SimulatedRobot robot(robot::paperRobot(), configFor(timestepOf(state)).robot);
    robot.advance(0.5);
    for (auto _ : state) {
        robot.advance(kPeriodS);
    }
    realTimeFactor(state, kPeriodS);
}
BENCHMARK(BM_PhysicsPeriod)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_SensorModel(benchmark::State& state) {
    const auto d = robot::paperRobot();
    sim::SensorModel model(d, sim::SensorConfig{}, 1);
    sim::PadForces forces{};
    forces.fill(2.8);
    for (auto _ : state) {
        benchmark::DoNotOptimize(model.sample(forces, 1.0));
    }
}
BENCHMARK(BM_SensorModel)->Unit(benchmark::kNanosecond);

/// The codec's work in one period, both sides: the robot encodes its sensor frame, the console
/// decodes it, encodes the command answering it, the robot decodes that.
void BM_ProtocolPath(benchmark::State& state) {
    link::Encoder robotOut;
    link::Encoder consoleOut;
    link::Decoder robotIn;
    link::Decoder consoleIn;
    link::SensorFrame frame;
    frame.forces = {150, 160, 140, 155, 150, 160, 140, 155};
    frame.servoPositions = robot::paperRobot().homePosture();
    const link::JointAngles home = robot::paperRobot().homePosture();
    std::size_t frames = 0;
    for (auto _ : state) {
        std::uint16_t seq = 0;
        consoleIn.feed(robotOut.encode(frame).bytes(), [&](const link::Frame& f) { seq = f.seq; });
        robotIn.feed(consoleOut.encode(link::JointCommand{seq, home}).bytes(),
                     [&](const link::Frame&) { ++frames; });
    }
    benchmark::DoNotOptimize(frames);
}
BENCHMARK(BM_ProtocolPath)->Unit(benchmark::kNanosecond);

void BM_FullProtocolInProcess(benchmark::State& state) {
    link::Decoder console;
    link::Encoder consoleOut;
    std::optional<std::uint16_t> lastSensor;
    sim::Simulator sim(robot::paperRobot(), configFor(timestepOf(state)),
                       [&](std::span<const std::uint8_t> bytes) {
                           console.feed(bytes, [&](const link::Frame& f) {
                               if (std::holds_alternative<link::SensorFrame>(f.message)) {
                                   lastSensor = f.seq;
                               }
                           });
                       });
    const link::JointAngles home = robot::paperRobot().homePosture();
    sim.write(consoleOut.encode(link::Hello{}).bytes());
    for (auto _ : state) {
        sim.runPeriod();
        sim.write(consoleOut.encode(link::JointCommand{*lastSensor, home}).bytes());
    }
    if (sim.robot().fallen() || sim.endpoint().holdActive()) {
        state.SkipWithError("the robot did not stand through the run");
    }
    realTimeFactor(state, kPeriodS);
}
BENCHMARK(BM_FullProtocolInProcess)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// The console's end of a pseudo-terminal, raw, blocking reads through poll.
class PtyConsole {
public:
    explicit PtyConsole(const std::string& path)
        : fd_(open(path.c_str(), O_RDWR | O_NOCTTY)) {
        termios t{};
        tcgetattr(fd_, &t);
        cfmakeraw(&t);
        tcsetattr(fd_, TCSANOW, &t);
    }
    ~PtyConsole() { close(fd_); }
    PtyConsole(const PtyConsole&) = delete;
    PtyConsole& operator=(const PtyConsole&) = delete;

    void send(const link::Message& m) {
        const link::EncodedFrame f = encoder_.encode(m);
        benchmark::DoNotOptimize(write(fd_, f.data.data(), f.size));
    }

    /// The sequence number of the next sensor frame (nullopt after 2 s of silence).
    std::optional<std::uint16_t> nextSensor() {
        std::optional<std::uint16_t> seq;
        std::array<std::uint8_t, 256> buffer{};
        while (!seq) {
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, 2000) <= 0) {
                return std::nullopt;
            }
            const ssize_t n = read(fd_, buffer.data(), buffer.size());
            if (n <= 0) {
                return std::nullopt;
            }
            decoder_.feed(std::span(buffer.data(), static_cast<std::size_t>(n)),
                          [&seq](const link::Frame& f) {
                              if (std::holds_alternative<link::SensorFrame>(f.message)) {
                                  seq = f.seq;
                              }
                          });
        }
        return seq;
    }

private:
    int fd_;
    link::Encoder encoder_;
    link::Decoder decoder_;
};

void BM_FastModeOverPty(benchmark::State& state) {
    sim::Simulator sim(robot::paperRobot(), configFor(timestepOf(state)));
    sim::PtyPort port(115200);
    sim::ServerConfig config;
    config.pace = sim::Pace::Fast;
    sim::SimServer server(sim, port, config);
    std::atomic<bool> stop{false};
    std::thread robotThread([&] { server.run(stop); });
    {
        PtyConsole console(port.address());
        const link::JointAngles home = robot::paperRobot().homePosture();
        console.send(link::Hello{});
        for (auto _ : state) {
            const auto seq = console.nextSensor();
            if (!seq) {
                state.SkipWithError("no sensor frame from the robot");
                break;
            }
            console.send(link::JointCommand{*seq, home});
        }
    }
    stop = true;
    robotThread.join();
    realTimeFactor(state, kPeriodS);
    state.counters["stalls"] = static_cast<double>(server.stats().stalls);
}
BENCHMARK(BM_FastModeOverPty)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

} // namespace

BENCHMARK_MAIN();
