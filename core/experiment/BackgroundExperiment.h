#pragma once
// An experiment run off the caller's thread (the console's Experiments menu): the walks on their
// workers, the progress and the end as signals on the caller's thread, cancel at any time; the
// same ExperimentBody zmpctl experiment runs, so the same numbers for the same seeds.

#include "Experiment.h"
#include "ExperimentReport.h"

#include <QObject>
#include <QString>
#include <QThread>

#include <memory>

namespace zmp::experiment {

class BackgroundExperiment : public QObject {
    Q_OBJECT
public:
    BackgroundExperiment(ExperimentSetup setup, ExperimentBody body, QObject* parent = nullptr);
    /// Cancels a run under way and waits for its walks to hold and close their sessions.
    ~BackgroundExperiment() override;

    /// Makes the sessions' folder and starts the walks; finished(false, why), queued, when the
    /// folder cannot be made. Once.
    void start();
    /// No further walk starts; those under way are interrupted (the robot holds, the session is
    /// closed). The report then holds the walks that ended.
    void cancel();
    bool isRunning() const { return thread_ && thread_->isRunning(); }
    /// The experiment (its folder, status, sessions); null before start() made it.
    const Experiment* experiment() const { return experiment_.get(); }
    /// Valid once finished(true, ...) came; its json has the header (Experiment::withHeader).
    const ExperimentReport& report() const { return report_; }

signals:
    /// The walks are known: `total` in all.
    void planned(int total);
    /// One walk ended: its progress line (experiment::progressText), walks ended so far, in all.
    void progressed(const QString& line, int done, int total);
    /// The experiment ended (ok: report() holds it, cancelled or not; else `error` says why,
    /// e.g. a session that exists already).
    void finished(bool ok, const QString& error);

private:
    ExperimentSetup setup_;
    ExperimentBody body_;
    std::unique_ptr<Experiment> experiment_;
    std::unique_ptr<QThread> thread_;
    ExperimentReport report_;
    QString error_;
};

} // namespace zmp::experiment
