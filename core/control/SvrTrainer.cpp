#include "control/SvrTrainer.h"

#include "control/Errors.h"
#include "control/LibsvmProblem.h"
#include "control/SvrGridSearch.h"
#include "control/TextInput.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace zmp::control {

namespace {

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
        silenceLibsvm();

        HyperParameters chosen = candidates.front();
        std::vector<GridPoint> grid;
        if (options_.grid) {
            SvrGridSearch search(nodes, targets_, options_, tolerance_);
            grid = search.run(
                candidates, folds,
                [this](const std::optional<GridPoint>& finished) {
                    if (!finished) {
                        ++done_;
                    }
                    report(finished);
                },
                cancel_);
            double best = std::numeric_limits<double>::infinity();
            for (const GridPoint& point : grid) { // the first in grid order on a tie
                if (point.cvMse_rad2 < best) {
                    best = point.cvMse_rad2;
                    chosen = point.parameters;
                }
            }
        }
        TrainingResult result{trainAll(nodes, chosen), scaling, samples_.kind, chosen,
                              std::move(grid),         folds,   0.0,           tolerance_};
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
    LibsvmModel train(svm_problem& problem, const HyperParameters& p) {
        if (cancel_ != nullptr && cancel_->load()) {
            throw TrainingCancelled();
        }
        const svm_parameter param = libsvmParameter(options_, p, tolerance_);
        if (const char* error = svm_check_parameter(&problem, &param)) {
            throw InputError(std::string("train: libsvm refuses the parameters: ") + error);
        }
        LibsvmModel model(svm_train(&problem, &param));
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
        const LibsvmModel model = train(problem, p);
        return toSvrModel(*model, options_, p.gamma);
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

TrainingGrid gridFor(const ControlSamples& samples, const GridSettings& settings) {
    const double base = targetSpread(samples);
    TrainingGrid grid{{}, {}, settings.gamma};
    for (const double factor : settings.cFactor) {
        grid.c.push_back(factor * base);
    }
    for (const double factor : settings.epsilonFactor) {
        grid.epsilon.push_back(factor * base);
    }
    return grid;
}

TrainingGrid defaultGrid(const ControlSamples& samples) {
    return gridFor(samples, GridSettings{});
}

TrainingResult trainSvr(const ControlSamples& samples, const TrainerOptions& options,
                        const ProgressCallback& progress, const std::atomic<bool>* cancel) {
    return Trainer(samples, options, progress, cancel).run();
}

} // namespace zmp::control
