#include "widgets/SvrTrainingRun.h"

#include "control/Errors.h"
#include "session/TeacherSamples.h"

#include <QFile>
#include <QMetaObject>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <filesystem>

namespace zmp::widgets {

/// What one training's thread works on; the GUI thread reads it only once the thread ended.
struct SvrTrainingRun::Job {
    std::vector<std::filesystem::path> sessions;
    control::GridSettings grid;
    control::TrainerOptions options;
    std::atomic<bool> cancel{false};

    enum class Outcome { Finished, Failed, Cancelled };
    Outcome outcome = Outcome::Finished;
    QString why;
    control::ControlSamples samples;
    std::optional<control::TrainingResult> result;
};

namespace {

// The grid point's index in the order trainSvr tries them (C, then epsilon, then gamma).
int indexOf(const control::TrainingGrid& grid, const control::HyperParameters& p) {
    int index = 0;
    for (const double c : grid.c) {
        for (const double epsilon : grid.epsilon) {
            for (const double gamma : grid.gamma) {
                if (c == p.c && epsilon == p.epsilon && gamma == p.gamma) {
                    return index;
                }
                ++index;
            }
        }
    }
    return -1;
}

} // namespace

SvrTrainingRun::SvrTrainingRun(QObject* parent)
    : QObject(parent) {}

SvrTrainingRun::~SvrTrainingRun() {
    if (current_) {
        current_->cancel = true;
    }
    for (QThread* thread : threads_) {
        thread->wait(); // at most the fits under way
        delete thread;
    }
}

int SvrTrainingRun::draining() const {
    return static_cast<int>(threads_.size()) - (running() ? 1 : 0);
}

template <typename F> void SvrTrainingRun::post(const std::shared_ptr<Job>& job, F f) {
    // Queued to this object's thread; dropped there when the job was cancelled meanwhile.
    QMetaObject::invokeMethod(
        this,
        [this, weak = std::weak_ptr<Job>(job), f = std::move(f)] {
            const auto j = weak.lock();
            if (j && j == current_ && !j->cancel) {
                f();
            }
        },
        Qt::QueuedConnection);
}

bool SvrTrainingRun::start(const QStringList& sessions, const control::GridSettings& grid,
                           const control::TrainerOptions& options) {
    if (running()) {
        return false;
    }
    result_.reset();
    samples_ = {};
    auto job = std::make_shared<Job>();
    for (const QString& s : sessions) {
        job->sessions.emplace_back(QFile::encodeName(s).toStdString());
    }
    job->grid = grid;
    job->options = options;
    current_ = job;
    QThread* thread = QThread::create([this, job] {
        try {
            job->samples = session::teacherSamples(job->sessions);
            const int rows = static_cast<int>(job->samples.features.rows());
            const int files = static_cast<int>(job->sessions.size());
            post(job, [this, rows, files] { emit rowsRead(rows, files); });
            job->options.grid = control::gridFor(job->samples, job->grid);
            const control::TrainingGrid g = *job->options.grid;
            job->result = control::trainSvr(
                job->samples, job->options,
                [this, job, g](const control::TrainingProgress& p) {
                    if (p.finished) {
                        const int index = indexOf(g, p.finished->parameters);
                        const double mse = p.finished->cvMse_rad2;
                        post(job, [this, index, mse] { emit pointFinished(index, mse); });
                    } else {
                        const int done = p.done;
                        const int total = p.total;
                        post(job, [this, done, total] { emit progress(done, total); });
                    }
                },
                &job->cancel);
            job->outcome = Job::Outcome::Finished;
        } catch (const control::TrainingCancelled&) {
            job->outcome = Job::Outcome::Cancelled;
        } catch (const std::exception& e) { // InputError, SessionError, bad_alloc
            job->outcome = Job::Outcome::Failed;
            job->why = QString::fromStdString(e.what());
        }
    });
    threads_.push_back(thread);
    connect(thread, &QThread::finished, this, [this, job, thread] { ended(job, thread); });
    thread->start();
    return true;
}

void SvrTrainingRun::cancel() {
    if (!current_) {
        return;
    }
    current_->cancel = true;
    current_.reset(); // what its thread still posts is dropped; its end only frees the thread
    emit cancelled();
}

void SvrTrainingRun::ended(const std::shared_ptr<Job>& job, QThread* thread) {
    thread->wait();
    threads_.erase(std::remove(threads_.begin(), threads_.end(), thread), threads_.end());
    thread->deleteLater();
    if (job != current_) {
        return; // cancelled: said so already
    }
    current_.reset();
    switch (job->outcome) {
    case Job::Outcome::Finished:
        samples_ = std::move(job->samples);
        options_ = job->options;
        result_ = std::move(job->result);
        emit finished();
        break;
    case Job::Outcome::Failed:
        emit failed(job->why);
        break;
    case Job::Outcome::Cancelled: // cancelled, but not through cancel(): cannot happen
        emit cancelled();
        break;
    }
}

} // namespace zmp::widgets
