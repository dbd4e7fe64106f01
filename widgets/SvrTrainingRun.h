#pragma once

#include "control/ControlSamples.h"
#include "control/SvrTrainer.h"

#include <QObject>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

class QThread;

namespace zmp::widgets {

/// One SVR training at a time off the GUI thread (issue 14): the PD teacher's rows of the
/// sessions (session::teacherSamples), then control::trainSvr, its grid search spread over the
/// cores, as `zmpctl svr train --from-session` does. Signals arrive on the thread that owns this
/// object. cancel() ends the training at once for the operator: cancelled() is emitted before it
/// returns, nothing of it is kept or reported after, and no fit starts after it; a libsvm fit
/// under way cannot be interrupted, so its thread ends in the background when that fit ends
/// (docs/controller.md; draining() says how many). Destroying the run waits for those.
class SvrTrainingRun : public QObject {
    Q_OBJECT
public:
    explicit SvrTrainingRun(QObject* parent = nullptr);
    ~SvrTrainingRun() override;

    bool running() const { return current_ != nullptr; }
    /// Threads of cancelled trainings still finishing the fit they were in.
    int draining() const;
    /// Starts a training (false, nothing started, while one runs). options.grid is filled from
    /// `grid` once the rows are read; options.folds and options.workers are used as they are.
    bool start(const QStringList& sessions, const control::GridSettings& grid,
               const control::TrainerOptions& options);
    void cancel();

    /// The last finished training and what it was trained on (none before one finished, and
    /// none once another started).
    const std::optional<control::TrainingResult>& result() const { return result_; }
    const control::ControlSamples& samples() const { return samples_; }
    const control::TrainerOptions& options() const { return options_; }

signals:
    /// After the rows were read: how many, from how many sessions.
    void rowsRead(int rows, int sessions);
    /// After each libsvm fit: done of total (grid points x folds + the final fit).
    void progress(int done, int total);
    /// A grid point's cross-validation is complete (its index in grid order).
    void pointFinished(int index, double cvMse_rad2);
    void finished();
    /// The sessions or the parameters were refused (the reader's or the trainer's message).
    void failed(const QString& why);
    void cancelled();

private:
    struct Job;
    void ended(const std::shared_ptr<Job>& job, QThread* thread);
    /// Runs `f` on this object's thread if `job` is still the training in hand.
    template <typename F> void post(const std::shared_ptr<Job>& job, F f);

    std::shared_ptr<Job> current_;
    std::vector<QThread*> threads_; ///< every thread not yet ended (current and draining)
    std::optional<control::TrainingResult> result_;
    control::ControlSamples samples_;
    control::TrainerOptions options_;
};

} // namespace zmp::widgets
