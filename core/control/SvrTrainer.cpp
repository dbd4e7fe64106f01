#include "control/SvrTrainer.h"

#include "control/Errors.h"
#include "control/TextInput.h"

#include <libsvm/svm.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace zmp::control {

namespace {

void quiet(const char*) {}

// The rows as libsvm's sparse nodes, every feature written (zeros too), each row ended by -1.
class LibsvmRows {
public:
    explicit LibsvmRows(const Eigen::MatrixXd& features)
        : width_(features.cols())
        , nodes_(static_cast<std::size_t>(features.rows() * (width_ + 1))) {
        for (Eigen::Index i = 0; i < features.rows(); ++i) {
            svm_node* row = this->row(i);
            for (Eigen::Index j = 0; j < width_; ++j) {
                row[j] = {static_cast<int>(j + 1), features(i, j)};
            }
            row[width_] = {-1, 0.0};
        }
    }
    svm_node* row(Eigen::Index i) { return &nodes_[static_cast<std::size_t>(i * (width_ + 1))]; }

private:
    Eigen::Index width_;
    std::vector<svm_node> nodes_;
};

struct ModelDeleter {
    void operator()(svm_model* model) const { svm_free_and_destroy_model(&model); }
};
using ModelPointer = std::unique_ptr<svm_model, ModelDeleter>;

svm_parameter libsvmParameter(const TrainerOptions& options, const HyperParameters& p,
                              double tolerance) {
    svm_parameter param{};
    param.svm_type = EPSILON_SVR;
    switch (options.kernel.type) {
    case KernelType::Linear:
        param.kernel_type = LINEAR;
        break;
    case KernelType::Polynomial:
        param.kernel_type = POLY;
        break;
    case KernelType::Rbf:
        param.kernel_type = RBF;
        break;
    case KernelType::Sigmoid:
        param.kernel_type = SIGMOID;
        break;
    }
    param.degree = options.kernel.degree;
    param.gamma = p.gamma;
    param.coef0 = options.kernel.coef0;
    param.cache_size = options.cacheSize_mb;
    param.eps = tolerance;
    param.C = p.c;
    param.p = p.epsilon;
    param.nu = 0.5;
    param.shrinking = options.shrinking ? 1 : 0;
    param.probability = 0;
    return param;
}

// A libsvm model (trained in memory) as our dense model.
SvrModel toSvrModel(const svm_model& trained, const TrainerOptions& options, double gamma) {
    Eigen::Index width = 0;
    for (int i = 0; i < trained.l; ++i) {
        for (const svm_node* node = trained.SV[i]; node->index != -1; ++node) {
            width = std::max<Eigen::Index>(width, node->index);
        }
    }
    Eigen::MatrixXd vectors = Eigen::MatrixXd::Zero(trained.l, width);
    Eigen::VectorXd coefficients(trained.l);
    for (int i = 0; i < trained.l; ++i) {
        for (const svm_node* node = trained.SV[i]; node->index != -1; ++node) {
            vectors(i, node->index - 1) = node->value;
        }
        coefficients(i) = trained.sv_coef[0][i];
    }
    Kernel kernel = options.kernel;
    kernel.gamma = options.kernel.type == KernelType::Linear ? 0.0 : gamma;
    return SvrModel(SvmType::EpsilonSvr, kernel, std::move(vectors), std::move(coefficients),
                    trained.rho[0]);
}

void check(bool ok, const std::string& message) {
    if (!ok) {
        throw InputError("train: " + message);
    }
}

void checkParameters(const HyperParameters& p, KernelType kernel) {
    check(std::isfinite(p.c) && p.c > 0, "C must be > 0, got " + formatExact(p.c));
    check(std::isfinite(p.epsilon) && p.epsilon >= 0,
          "epsilon must be >= 0, got " + formatExact(p.epsilon));
    check(kernel == KernelType::Linear || (std::isfinite(p.gamma) && p.gamma > 0),
          "gamma must be > 0, got " + formatExact(p.gamma));
}

class Trainer {
public:
    Trainer(const ControlSamples& samples, const TrainerOptions& options,
            const ProgressCallback& progress, const std::atomic<bool>* cancel)
        : samples_(samples)
        , options_(options)
        , progress_(progress)
        , cancel_(cancel) {}

    TrainingResult run() {
        const Eigen::Index rows = samples_.features.rows();
        check(rows > 0, "no rows to train on");
        check(samples_.targets_rad.size() == rows, "a target is needed for every row");
        check(samples_.features.allFinite() && samples_.targets_rad.allFinite(),
              "the data has a value that is not finite");
        check(options_.kernel.degree >= 0, "the polynomial degree must be >= 0");
        check(std::isfinite(options_.kernel.coef0), "coef0 must be finite");
        check(options_.relativeTolerance > 0 && options_.cacheSize_mb > 0,
              "the tolerance and the cache size must be > 0");
        tolerance_ = options_.relativeTolerance * targetSpread(samples_);

        std::optional<FeatureScaling> scaling;
        Eigen::MatrixXd features = samples_.features;
        if (options_.scaleFeatures) {
            scaling = FeatureScaling::fit(samples_.features, options_.lower, options_.upper);
            features = scaling->apply(samples_.features);
        }
        LibsvmRows nodes(features);
        targets_ = samples_.targets_rad;

        std::vector<HyperParameters> candidates = gridPoints();
        int folds = 0;
        if (options_.grid) {
            folds = options_.folds;
            check(folds >= 2, "at least 2 folds are needed, got " + std::to_string(folds));
            check(rows >= 2 * folds, std::to_string(rows) + " rows are too few for " +
                                         std::to_string(folds) + " folds (2 rows a fold)");
        }
        total_ = static_cast<int>(candidates.size()) * folds + 1;
        svm_set_print_string_function(&quiet);

        HyperParameters chosen = candidates.front();
        std::vector<GridPoint> grid;
        if (options_.grid) {
            double best = std::numeric_limits<double>::infinity();
            for (const HyperParameters& p : candidates) {
                grid.push_back({p, crossValidate(nodes, p, folds)});
                if (grid.back().cvMse_rad2 < best) {
                    best = grid.back().cvMse_rad2;
                    chosen = p;
                }
                report(grid.back());
            }
        }
        TrainingResult result{
            trainAll(nodes, chosen), scaling, chosen, std::move(grid), folds, 0.0, tolerance_};
        double squares = 0.0;
        for (Eigen::Index i = 0; i < rows; ++i) {
            const Eigen::RowVectorXd x = features.row(i);
            const double r =
                result.model.predict(std::span<const double>(x.data(), x.size())) - targets_(i);
            squares += r * r;
        }
        result.trainingRmse_rad = std::sqrt(squares / static_cast<double>(rows));
        return result;
    }

private:
    std::vector<HyperParameters> gridPoints() const {
        if (!options_.grid) {
            checkParameters(options_.parameters, options_.kernel.type);
            return {options_.parameters};
        }
        const TrainingGrid& g = *options_.grid;
        // gamma means nothing to the linear kernel: do not multiply the grid by it.
        const std::vector<double> gammas = options_.kernel.type == KernelType::Linear
                                               ? std::vector<double>{options_.parameters.gamma}
                                               : g.gamma;
        check(!g.c.empty() && !g.epsilon.empty() && !gammas.empty(),
              "the grid needs at least one C, epsilon and gamma");
        std::vector<HyperParameters> points;
        for (const double c : g.c) {
            for (const double epsilon : g.epsilon) {
                for (const double gamma : gammas) {
                    points.push_back({c, epsilon, gamma});
                    checkParameters(points.back(), options_.kernel.type);
                }
            }
        }
        return points;
    }

    // libsvm's training on the given rows; the model refers to `problem`'s nodes.
    ModelPointer train(svm_problem& problem, const HyperParameters& p) {
        if (cancel_ != nullptr && cancel_->load()) {
            throw TrainingCancelled();
        }
        const svm_parameter param = libsvmParameter(options_, p, tolerance_);
        if (const char* error = svm_check_parameter(&problem, &param)) {
            throw InputError(std::string("train: libsvm refuses the parameters: ") + error);
        }
        ModelPointer model(svm_train(&problem, &param));
        ++done_;
        report(std::nullopt);
        return model;
    }

    SvrModel trainAll(LibsvmRows& nodes, const HyperParameters& p) {
        std::vector<svm_node*> x;
        std::vector<double> y;
        for (Eigen::Index i = 0; i < targets_.size(); ++i) {
            x.push_back(nodes.row(i));
            y.push_back(targets_(i));
        }
        svm_problem problem{static_cast<int>(y.size()), y.data(), x.data()};
        const ModelPointer model = train(problem, p);
        return toSvrModel(*model, options_, p.gamma);
    }

    double crossValidate(LibsvmRows& nodes, const HyperParameters& p, int folds) {
        const Eigen::Index rows = targets_.size();
        double squares = 0.0;
        for (int f = 0; f < folds; ++f) {
            const Eigen::Index begin = rows * f / folds;
            const Eigen::Index end = rows * (f + 1) / folds;
            std::vector<svm_node*> x;
            std::vector<double> y;
            for (Eigen::Index i = 0; i < rows; ++i) {
                if (i < begin || i >= end) {
                    x.push_back(nodes.row(i));
                    y.push_back(targets_(i));
                }
            }
            svm_problem problem{static_cast<int>(y.size()), y.data(), x.data()};
            const ModelPointer model = train(problem, p);
            for (Eigen::Index i = begin; i < end; ++i) {
                const double r = svm_predict(model.get(), nodes.row(i)) - targets_(i);
                squares += r * r;
            }
        }
        return squares / static_cast<double>(rows);
    }

    void report(const std::optional<GridPoint>& finished) const {
        if (progress_) {
            progress_(TrainingProgress{done_, total_, finished});
        }
    }

    const ControlSamples& samples_;
    const TrainerOptions& options_;
    const ProgressCallback& progress_;
    const std::atomic<bool>* cancel_;
    Eigen::VectorXd targets_;
    double tolerance_ = 0.0;
    int done_ = 0;
    int total_ = 0;
};

} // namespace

double targetSpread(const ControlSamples& samples) {
    double spread = 0.0;
    if (samples.targets_rad.size() > 1) {
        const double mean = samples.targets_rad.mean();
        spread = std::sqrt((samples.targets_rad.array() - mean).square().sum() /
                           static_cast<double>(samples.targets_rad.size() - 1));
    }
    return std::isfinite(spread) && spread > 0 ? spread : 1e-3;
}

TrainingGrid defaultGrid(const ControlSamples& samples) {
    const double base = targetSpread(samples);
    return {{0.1, 1.0, 10.0, 100.0}, {0.01 * base, 0.1 * base}, {0.1, 0.5, 2.0, 8.0}};
}

TrainingResult trainSvr(const ControlSamples& samples, const TrainerOptions& options,
                        const ProgressCallback& progress, const std::atomic<bool>* cancel) {
    return Trainer(samples, options, progress, cancel).run();
}

} // namespace zmp::control
