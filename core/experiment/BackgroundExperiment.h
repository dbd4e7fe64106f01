#pragma once
// An experiment run off the caller's thread (the console's Experiments menu): the walks on
// their workers, progress and the end as signals on the caller's thread, cancel at any time.

#include "Experiment.h"
#include "Sweep.h"
#include "TextTable.h"

#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QThread>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace zmp::experiment {

/// What a finished experiment shows: its table, its JSON, the sweep's grid (for the heat map),
/// the sessions it recorded.
struct ExperimentReport {
    TextTable table;
    QJsonObject json;
    std::optional<SweepResult> sweep;
    std::vector<std::string> sessions; ///< the recorded sessions' paths, in the order walked
    bool interrupted = false;
    int status = 0; ///< Experiment::status()
};

class BackgroundExperiment : public QObject {
    Q_OBJECT
public:
    /// `body` runs the experiment (runTable1, runTable2, runSweep) and makes its report's table
    /// and JSON; the rest of the report is filled in here.
    using Body = std::function<ExperimentReport(Experiment&)>;

    BackgroundExperiment(ExperimentSetup setup, Body body, QObject* parent = nullptr);
    /// Cancels a run under way and waits for its walks to hold and close their sessions.
    ~BackgroundExperiment() override;

    /// Makes the sessions' folder and starts the walks; finished(false, why) when the folder
    /// cannot be made. Once.
    void start();
    /// No further walk starts; those under way are interrupted (the robot holds).
    void cancel();
    bool isRunning() const { return thread_ && thread_->isRunning(); }
    /// Valid once finished(true, ...) came.
    const ExperimentReport& report() const { return report_; }

signals:
    /// One walk ended: its progress line, walks ended so far, walks in all.
    void progressed(const QString& line, int done, int total);
    /// The experiment ended (ok: report() holds it; else `error` says why, e.g. a session that
    /// exists already).
    void finished(bool ok, const QString& error);

private:
    ExperimentSetup setup_;
    Body body_;
    std::unique_ptr<Experiment> experiment_;
    std::unique_ptr<QThread> thread_;
    ExperimentReport report_;
    QString error_;
};

} // namespace zmp::experiment
