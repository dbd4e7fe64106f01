#include "control/SvrGridSearch.h"

#include "control/Errors.h"

#include <algorithm>
#include <thread>

namespace zmp::control {

int trainingWorkers(int requested, std::size_t tasks) {
    std::size_t workers = requested > 0 ? static_cast<std::size_t>(requested)
                                        : std::max(1U, std::thread::hardware_concurrency());
    workers = std::min(workers, std::max<std::size_t>(tasks, 1));
    return static_cast<int>(workers);
}

SvrGridSearch::SvrGridSearch(LibsvmRows& rows, const Eigen::VectorXd& targets,
                             const TrainerOptions& options, double tolerance)
    : rows_(rows)
    , targets_(targets)
    , options_(options)
    , tolerance_(tolerance) {}

std::vector<GridPoint> SvrGridSearch::run(const std::vector<HyperParameters>& points, int folds,
                                          const Report& report, const std::atomic<bool>* cancel) {
    points_ = &points;
    folds_ = folds;
    cancel_ = cancel;
    const std::size_t tasks = points.size() * static_cast<std::size_t>(folds);
    squares_.assign(points.size() * static_cast<std::size_t>(rows_.rows()), 0.0);
    foldsLeft_.assign(points.size(), folds);
    next_ = 0;
    stop_ = false;
    events_.clear();
    error_ = nullptr;
    // svm_check_parameter once a point, here, so that workers meet no refusal.
    {
        std::vector<double> y(static_cast<std::size_t>(rows_.rows()), 0.0);
        std::vector<svm_node*> x(y.size());
        for (Eigen::Index i = 0; i < rows_.rows(); ++i) {
            x[static_cast<std::size_t>(i)] = rows_.row(i);
        }
        svm_problem problem{static_cast<int>(y.size()), y.data(), x.data()};
        for (const HyperParameters& p : points) {
            const svm_parameter param = libsvmParameter(options_, p, tolerance_);
            if (const char* error = svm_check_parameter(&problem, &param)) {
                throw InputError(std::string("train: libsvm refuses the parameters: ") + error);
            }
        }
    }
    silenceLibsvm();

    const int workers = trainingWorkers(options_.workers, tasks);
    running_ = workers;
    std::vector<std::thread> threads;
    threads.reserve(static_cast<std::size_t>(workers));
    for (int w = 0; w < workers; ++w) {
        threads.emplace_back([this] { work(); });
    }
    const auto joinAll = [&] {
        for (std::thread& t : threads) {
            t.join();
        }
    };
    try {
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return !events_.empty() || running_ == 0; });
            while (!events_.empty()) {
                const std::optional<std::size_t> event = events_.front();
                events_.pop_front();
                if (stopping()) {
                    continue; // cancelled or failed: nothing more is reported
                }
                std::optional<GridPoint> finished;
                if (event) {
                    finished = GridPoint{points[*event], meanSquare(*event)};
                }
                lock.unlock();
                if (report) {
                    report(finished);
                }
                lock.lock();
            }
            if (running_ == 0) {
                break;
            }
        }
    } catch (...) {
        stop_ = true; // a report threw: stop the workers before it goes on
        joinAll();
        throw;
    }
    joinAll();
    if (error_) {
        std::rethrow_exception(error_);
    }
    if (cancel_ != nullptr && cancel_->load()) {
        throw TrainingCancelled();
    }
    std::vector<GridPoint> result;
    result.reserve(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
        result.push_back({points[p], meanSquare(p)});
    }
    return result;
}

bool SvrGridSearch::stopping() const {
    return stop_.load() || (cancel_ != nullptr && cancel_->load());
}

void SvrGridSearch::work() {
    const std::size_t tasks = points_->size() * static_cast<std::size_t>(folds_);
    for (;;) {
        if (stopping()) {
            break;
        }
        const std::size_t task = next_.fetch_add(1);
        if (task >= tasks) {
            break;
        }
        const std::size_t point = task / static_cast<std::size_t>(folds_);
        try {
            fit(point, static_cast<int>(task % static_cast<std::size_t>(folds_)));
        } catch (...) {
            const std::scoped_lock lock(mutex_);
            if (!error_) {
                error_ = std::current_exception();
            }
            stop_ = true;
            break;
        }
        const std::scoped_lock lock(mutex_);
        events_.emplace_back(std::nullopt);
        if (--foldsLeft_[point] == 0) {
            events_.emplace_back(point);
        }
        wake_.notify_one();
    }
    const std::scoped_lock lock(mutex_);
    --running_;
    wake_.notify_one();
}

void SvrGridSearch::fit(std::size_t point, int fold) {
    const Eigen::Index rows = rows_.rows();
    const Eigen::Index begin = rows * fold / folds_;
    const Eigen::Index end = rows * (fold + 1) / folds_;
    std::vector<svm_node*> x;
    std::vector<double> y;
    x.reserve(static_cast<std::size_t>(rows - (end - begin)));
    y.reserve(x.capacity());
    for (Eigen::Index i = 0; i < rows; ++i) {
        if (i < begin || i >= end) {
            x.push_back(rows_.row(i));
            y.push_back(targets_(i));
        }
    }
    svm_problem problem{static_cast<int>(y.size()), y.data(), x.data()};
    const svm_parameter param = libsvmParameter(options_, (*points_)[point], tolerance_);
    const LibsvmModel model(svm_train(&problem, &param));
    double* squares = &squares_[point * static_cast<std::size_t>(rows)];
    for (Eigen::Index i = begin; i < end; ++i) {
        const double r = svm_predict(model.get(), rows_.row(i)) - targets_(i);
        squares[i] = r * r;
    }
}

double SvrGridSearch::meanSquare(std::size_t point) const {
    const Eigen::Index rows = rows_.rows();
    const double* squares = &squares_[point * static_cast<std::size_t>(rows)];
    double sum = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i) {
        sum += squares[i]; // in row order, whichever worker wrote which fold
    }
    return sum / static_cast<double>(rows);
}

} // namespace zmp::control
