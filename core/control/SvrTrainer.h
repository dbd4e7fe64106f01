#pragma once

#include "control/ControlSamples.h"
#include "control/FeatureScaling.h"
#include "control/SvrModel.h"

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace zmp::control {

/// The hyperparameters of an epsilon-SVR: C (penalty), epsilon (the tube's half width, in the
/// target's unit: rad) and gamma (the kernel's, on the scaled features).
struct HyperParameters {
    double c = 1.0;
    double epsilon = 0.1;
    double gamma = 0.5;
};

/// The candidates of a grid search; every combination is cross-validated.
struct TrainingGrid {
    std::vector<double> c;
    std::vector<double> epsilon;
    std::vector<double> gamma;
};

/// A grid as the operator gives it, before the data are known: epsilon as factors of the
/// targets' standard deviation (targetSpread). The defaults are the default grid's.
/// C and epsilon are factors of the targets' standard deviation s: an epsilon-SVR on targets y
/// with (C, epsilon) is the same problem as on y / s with (C / s, epsilon / s), its solution
/// scaled by s. So a factor means the same on corrections of centiradians as on targets of
/// order 1, where libsvm's usual grids (C 0.1-100) are well posed; C in radians (0.1-100 on
/// corrections whose s is about 3e-3 rad) was C 30-30,000 on unit targets, where libsvm's solver
/// hits its iteration limit and a 2,000-row grid took many minutes.
struct GridSettings {
    std::vector<double> cFactor{0.1, 1.0, 10.0, 100.0};
    std::vector<double> epsilonFactor{0.01, 0.1};
    std::vector<double> gamma{0.1, 0.5, 2.0, 8.0};
};

/// The grid of `settings` for these samples (C and epsilon = factor x targetSpread(samples)).
TrainingGrid gridFor(const ControlSamples& samples, const GridSettings& settings);

/// The default grid: C in {0.1, 1, 10, 100} and epsilon in {0.01, 0.1} times the targets'
/// standard deviation (1e-3 rad if they do not vary); gamma in {0.1, 0.5, 2, 8} (features
/// scaled to [-1, 1]): gridFor(samples, GridSettings{}).
TrainingGrid defaultGrid(const ControlSamples& samples);

struct TrainerOptions {
    /// The kernel; its gamma is taken from the hyperparameters. RBF by default.
    Kernel kernel;
    /// Used as they are when there is no grid.
    HyperParameters parameters;
    /// When set, C, epsilon and gamma are chosen by k-fold cross-validation over it.
    std::optional<TrainingGrid> grid;
    int folds = 5;
    /// Scale the features to [lower, upper] as svm-scale does (the scaling is saved).
    bool scaleFeatures = true;
    double lower = -1.0;
    double upper = 1.0;
    /// libsvm's stopping tolerance (svm-train -e) relative to the targets' standard deviation.
    /// libsvm's is absolute, in the target's unit; its default 1e-3 suits targets of order 1,
    /// and corrections of a few centiradians would stop the solver long before the tube is met.
    double relativeTolerance = 1e-3;
    /// libsvm's kernel cache (-m) and shrinking heuristics (-h): svm-train's defaults.
    double cacheSize_mb = 100.0;
    bool shrinking = true;
    /// The cross-validation's fits are spread over this many threads; 0: one a core
    /// (std::thread::hardware_concurrency()). The result does not depend on it.
    int workers = 0;
};

/// One grid point's cross-validated mean squared error, rad^2.
struct GridPoint {
    HyperParameters parameters;
    double cvMse_rad2 = 0.0;
};

/// Reported after each libsvm training (done of total), and with the grid point when its
/// cross-validation is complete.
struct TrainingProgress {
    int done = 0;
    int total = 0;
    std::optional<GridPoint> finished;
};

using ProgressCallback = std::function<void(const TrainingProgress&)>;

struct TrainingResult {
    SvrModel model;                               ///< on the scaled features
    std::optional<FeatureScaling> scaling;        ///< to apply to the two features before the model
    SvrFeatures features = SvrFeatures::ZmpError; ///< what the model reads: the rows' kind
    HyperParameters chosen;
    std::vector<GridPoint> grid;   ///< in the order tried; empty without a grid
    int folds = 0;                 ///< 0 without a grid
    double trainingRmse_rad = 0.0; ///< of the final model on all rows
    double tolerance_rad = 0.0;    ///< libsvm's stopping tolerance as used
};

/// The targets' standard deviation, or 1e-3 rad when they do not vary (the unit of epsilon's
/// default grid and of the stopping tolerance).
double targetSpread(const ControlSamples& samples);

/// Trains an epsilon-SVR with libsvm's svm_train on samples.features -> samples.targets_rad.
/// With a grid: each combination is trained on k-1 folds and tested on the remaining one, for
/// every fold; folds are contiguous blocks of rows (the rows of a walk are a time series, and
/// interleaved folds would test on neighbours of training rows); the lowest mean squared error
/// wins (the first in grid order on a tie); the final model is then trained on every row.
/// The grid's (point, fold) fits run on options.workers threads (SvrGridSearch); the chosen
/// point and every error are the same for any number of workers.
/// Plain C++ for a worker thread: `progress` is called on the calling thread; `cancel` is
/// polled before each libsvm training (one training cannot be interrupted) and, once set,
/// makes this throw TrainingCancelled as soon as the trainings under way have ended. InputError for
/// too few rows or a bad parameter. libsvm's own console output is silenced (a process-wide setting
/// of libsvm).
TrainingResult trainSvr(const ControlSamples& samples, const TrainerOptions& options,
                        const ProgressCallback& progress = {},
                        const std::atomic<bool>* cancel = nullptr);

} // namespace zmp::control
