// One prediction of a 500-support-vector RBF model with 2 features: ours against libsvm's
// svm_predict in the same process, on the same model file and the same inputs (their outputs
// are checked equal first). Then the whole controller for one control period (scaling, model,
// output stage), PD for comparison, and the exp variants that make the difference.
#include "control/FeatureScaling.h"
#include "control/OutputStage.h"
#include "control/PdController.h"
#include "control/SimdKernels.h"
#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "control/SvrModel.h"
#include "control/SvrModelReader.h"
#include "control/TextInput.h"

#include <benchmark/benchmark.h>
#include <libsvm/svm.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <time.h>
#include <unistd.h>
#include <vector>

using namespace zmp::control;

namespace {

constexpr int kSupportVectors = 500;
constexpr std::size_t kInputs = 1024;

struct ModelDeleter {
    void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};

// The same model for both: written once as libsvm text, read by libsvm's loader and by ours.
struct Fixture {
    std::unique_ptr<svm_model, ModelDeleter> libsvm;
    std::optional<SvrModel> ours;
    std::vector<std::array<svm_node, 3>> libsvmInputs;
    std::vector<std::array<double, 2>> inputs;
    std::string problem; // non-empty when the two disagree

    Fixture() {
        std::mt19937 random(2024);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        std::string text = "svm_type epsilon_svr\nkernel_type rbf\ngamma 0.5\nnr_class 2\n"
                           "total_sv " +
                           std::to_string(kSupportVectors) + "\nrho 0.1\nSV\n";
        for (int i = 0; i < kSupportVectors; ++i) {
            text += formatExact(unit(random)) + " 1:" + formatExact(unit(random)) +
                    " 2:" + formatExact(unit(random)) + "\n";
        }
        const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                           ("bench_svr_" + std::to_string(getpid()) + ".svr");
        std::ofstream(path) << text;
        libsvm.reset(svm_load_model(path.c_str()));
        ours = loadSvrModel(path);
        std::filesystem::remove(path);
        for (std::size_t i = 0; i < kInputs; ++i) {
            const double e = 1.2 * unit(random), de = 1.2 * unit(random);
            inputs.push_back({e, de});
            libsvmInputs.push_back({svm_node{1, e}, svm_node{2, de}, svm_node{-1, 0.0}});
        }
        for (std::size_t i = 0; i < kInputs; ++i) {
            const double expected = svm_predict(libsvm.get(), libsvmInputs[i].data());
            const double actual = ours->predict(inputs[i]);
            // Relative to the sum of |coefficients| (kernel values are at most 1), as the unit
            // tests do with the exact scale.
            const double scale = ours->coefficients().cwiseAbs().sum() + 0.1;
            if (!(std::abs(actual - expected) <= 1e-12 * scale)) {
                problem = "ours and libsvm disagree at input " + std::to_string(i);
                break;
            }
        }
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

// The fixture, or nullptr (the benchmark skipped) when ours and libsvm disagree.
const Fixture* agreeingFixture(benchmark::State& state) {
    const Fixture& f = fixture();
    if (!f.problem.empty()) {
        state.SkipWithError(f.problem.c_str());
        return nullptr;
    }
    return &f;
}

// predict(i) for input i, cycling through the inputs.
template <typename Predict> void runPredictions(benchmark::State& state, Predict predict) {
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(predict(i));
        i = (i + 1) % kInputs;
    }
}

void BM_LibsvmPredict(benchmark::State& state) {
    if (const Fixture* f = agreeingFixture(state)) {
        runPredictions(state, [f](std::size_t i) {
            return svm_predict(f->libsvm.get(), f->libsvmInputs[i].data());
        });
    }
}
BENCHMARK(BM_LibsvmPredict);

void BM_OursPredict(benchmark::State& state) {
    if (const Fixture* f = agreeingFixture(state)) {
        runPredictions(state, [f](std::size_t i) { return f->ours->predict(f->inputs[i]); });
        state.SetLabel(std::string(toString(bestSimdIsa())));
    }
}
BENCHMARK(BM_OursPredict);

// This thread's CPU time in ns: unlike a wall clock it stops while the thread is descheduled,
// which on this shared machine happens often and would land on either side at random.
double threadCpuNs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

// The two alternately, in batches of 64 predictions, so that both see the same load of this
// shared machine; reports each one's CPU time per prediction and their ratio. Ours is
// SvrModel::predict (the widest instruction set this processor has); with an argument, the RBF
// sum of that instruction set's variant, which is what predict does for an RBF model.
void BM_SpeedupOverLibsvm(benchmark::State& state) {
    const Fixture* agreeing = agreeingFixture(state);
    if (agreeing == nullptr) {
        return;
    }
    const Fixture& f = *agreeing;
    const SvrModel& model = *f.ours;
    const RbfTerms terms{model.supportVectors().data(),
                         static_cast<std::size_t>(model.supportVectorCount()),
                         static_cast<std::size_t>(model.dimension()),
                         model.coefficients().data(),
                         model.kernel().gamma,
                         model.supportVectors().rowwise().norm().maxCoeff()};
    const bool chosen = state.range(0) >= 0;
    const auto isa = static_cast<SimdIsa>(std::max<std::int64_t>(state.range(0), 0));
    const auto predictOurs = [&](const std::array<double, 2>& x) {
        return chosen ? rbfWeightedSum(terms, x, 0.0, isa) - model.rho() : model.predict(x);
    };
    constexpr std::size_t kBatch = 64;
    double libsvm = 0.0, ours = 0.0;
    std::size_t i = 0, predictions = 0;
    for (auto _ : state) {
        const double t0 = threadCpuNs();
        for (std::size_t k = 0; k < kBatch; ++k) {
            benchmark::DoNotOptimize(
                svm_predict(f.libsvm.get(), f.libsvmInputs[(i + k) % kInputs].data()));
        }
        const double t1 = threadCpuNs();
        for (std::size_t k = 0; k < kBatch; ++k) {
            benchmark::DoNotOptimize(predictOurs(f.inputs[(i + k) % kInputs]));
        }
        const double t2 = threadCpuNs();
        libsvm += t1 - t0;
        ours += t2 - t1;
        i = (i + kBatch) % kInputs;
        predictions += kBatch;
    }
    const auto n = static_cast<double>(predictions);
    state.counters["libsvm_ns"] = libsvm / n;
    state.counters["ours_ns"] = ours / n;
    state.counters["speedup"] = libsvm / ours;
    state.SetLabel(std::string(toString(chosen ? isa : bestSimdIsa())));
}
BENCHMARK(BM_SpeedupOverLibsvm)->Arg(-1)->Repetitions(5)->ReportAggregatesOnly(true);

// One control period after another: the controller's correction through the output stage.
void runPeriods(benchmark::State& state, Controller& controller) {
    const Fixture& f = fixture();
    OutputStageConfig config;
    config.maxCorrection_rad = 0.3;
    config.maxRate_rad_per_s = 2.0;
    config.torso = {-0.6, 0.6};
    config.ankle = {-0.5, 0.5};
    OutputStage stage(config);
    std::size_t i = 0;
    for (auto _ : state) {
        // Inputs of a walk's size: |e| up to 2.4 cm, |Δe| up to 0.6 mm a period (the CoM's
        // error and its change given the same, for a model that reads those).
        const double e = 0.02 * f.inputs[i][0];
        const double de = 5e-4 * f.inputs[i][1];
        const double c = controller.correction({e, de, 0.01, e, de});
        benchmark::DoNotOptimize(stage.apply(c, 0.01, 0.05, -0.02));
        i = (i + 1) % kInputs;
    }
}

// The whole SVR controller for one period: features scaled, model, output stage.
void BM_SvrControllerPeriod(benchmark::State& state) {
    SvrController controller(*fixture().ours,
                             FeatureScaling(-1.0, 1.0, {{1, -0.02, 0.02}, {2, -5e-4, 5e-4}}),
                             SvrFeatures::ZmpError);
    runPeriods(state, controller);
}
BENCHMARK(BM_SvrControllerPeriod);

// The shipped default model (resources/control/default-svr.model, the CoM-state teacher's
// SVR), with its scaling, for one period: what the loop pays with the console's default.
void BM_DefaultSvrControllerPeriod(benchmark::State& state) {
    LoadedSvr loaded = loadSvr(ZMP_DEFAULT_SVR_MODEL);
    state.SetLabel(std::to_string(loaded.model.supportVectorCount()) + " support vectors");
    SvrController controller(std::move(loaded.model), std::move(loaded.scaling), loaded.features);
    runPeriods(state, controller);
}
BENCHMARK(BM_DefaultSvrControllerPeriod);

void BM_PdControllerPeriod(benchmark::State& state) {
    PdController controller({-2.0, -0.1, 0.02, 0.3});
    runPeriods(state, controller);
}
BENCHMARK(BM_PdControllerPeriod);

// exp of 500 values: each variant of ours, the C library's, and Eigen's.
std::vector<double> exponents() {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> value(-4.0, 0.0);
    std::vector<double> v(kSupportVectors);
    for (double& x : v) {
        x = value(random);
    }
    return v;
}

void BM_ExpOurs(benchmark::State& state) {
    const auto isa = static_cast<SimdIsa>(state.range(0));
    const std::vector<double> source = exponents();
    std::vector<double> v(source.size());
    for (auto _ : state) {
        vectorExp(source, v, isa);
        benchmark::DoNotOptimize(v.data());
    }
    state.SetLabel(std::string(toString(isa)));
}

void BM_ExpCLibrary(benchmark::State& state) {
    const std::vector<double> source = exponents();
    std::vector<double> v(source.size());
    for (auto _ : state) {
        for (std::size_t i = 0; i < v.size(); ++i) {
            v[i] = std::exp(source[i]);
        }
        benchmark::DoNotOptimize(v.data());
    }
}
BENCHMARK(BM_ExpCLibrary);

void BM_ExpEigen(benchmark::State& state) {
    const std::vector<double> source = exponents();
    Eigen::ArrayXd v(static_cast<Eigen::Index>(source.size()));
    const Eigen::Map<const Eigen::ArrayXd> in(source.data(), v.size());
    for (auto _ : state) {
        v = in.exp();
        benchmark::DoNotOptimize(v.data());
    }
}
BENCHMARK(BM_ExpEigen);

const int kRegistered = [] {
    for (const SimdIsa isa : supportedSimdIsas()) {
        benchmark::RegisterBenchmark("BM_ExpOurs", &BM_ExpOurs)->Arg(static_cast<int>(isa));
        benchmark::RegisterBenchmark("BM_SpeedupOverLibsvm", &BM_SpeedupOverLibsvm)
            ->Arg(static_cast<int>(isa))
            ->Repetitions(5)
            ->ReportAggregatesOnly(true);
    }
    return 0;
}();

} // namespace

BENCHMARK_MAIN();
