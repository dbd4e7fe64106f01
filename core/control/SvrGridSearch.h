#pragma once

#include "control/LibsvmProblem.h"
#include "control/SvrTrainer.h"

#include <Eigen/Core>

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

namespace zmp::control {

/// The workers a training uses: `requested`, or std::thread::hardware_concurrency() for 0
/// (1 where the machine does not say), never more than `tasks` (at least 1).
int trainingWorkers(int requested, std::size_t tasks);

/// k-fold cross-validation of every grid point, the (point, fold) fits spread over workers.
/// Each fit is libsvm's svm_train on the rows outside one contiguous fold, tested on the fold's
/// rows; a point's error is the mean of its rows' squared residuals, summed in row order, so the
/// result does not depend on the number of workers or on which worker fitted what.
class SvrGridSearch {
public:
    /// Called on the thread that runs run(): once after each fit (nullopt) and once with each
    /// point whose folds are all fitted, in the order they complete.
    using Report = std::function<void(const std::optional<GridPoint>& finished)>;

    SvrGridSearch(LibsvmRows& rows, const Eigen::VectorXd& targets, const TrainerOptions& options,
                  double tolerance);

    /// The points' cross-validated errors, in the order of `points`. `cancel` is polled by each
    /// worker before each fit (a fit cannot be interrupted): once it is set, no fit starts,
    /// nothing more is reported, and run() throws TrainingCancelled when the fits under way
    /// have ended. An error in a worker stops the others and is thrown here.
    std::vector<GridPoint> run(const std::vector<HyperParameters>& points, int folds,
                               const Report& report, const std::atomic<bool>* cancel);

private:
    void work();
    void fit(std::size_t point, int fold);
    bool stopping() const;
    double meanSquare(std::size_t point) const;

    LibsvmRows& rows_;
    const Eigen::VectorXd& targets_;
    const TrainerOptions& options_;
    const double tolerance_;

    const std::vector<HyperParameters>* points_ = nullptr;
    int folds_ = 0;
    const std::atomic<bool>* cancel_ = nullptr;
    std::vector<double> squares_; ///< points x rows: each held-out row's squared residual
    std::atomic<std::size_t> next_{0};
    std::atomic<bool> stop_{false};

    std::mutex mutex_; ///< guards what follows
    std::condition_variable wake_;
    std::deque<std::optional<std::size_t>> events_; ///< a fit done, or a point finished
    std::vector<int> foldsLeft_;
    int running_ = 0;
    std::exception_ptr error_;
};

} // namespace zmp::control
