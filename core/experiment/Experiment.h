#pragma once
// The run every experiment makes (docs/results.md): its sessions' folder, its walks spread over
// a pool of workers with their results in the order asked (so they do not depend on the number
// of workers), progress per walk, cancellation, its exit status and the JSON header.

#include "CancelToken.h"
#include "ExperimentSetup.h"
#include "WalkProgress.h"

#include "loop/ParameterSet.h"
#include "loop/WalkResult.h"

#include <QJsonObject>
#include <QTemporaryDir>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace zmp::experiment {

/// One walk an experiment asks for.
struct WalkJob {
    loop::ParameterSet parameters;
    std::uint64_t seed = 1;
    std::string label; ///< the session's file name without ".db"
};

/// How it went.
struct WalkRecord {
    bool ran = false; ///< false: cancelled before it started
    loop::WalkResult result{0};
    QJsonObject summary; ///< result.toJson()
    bool recorded = false;
    std::string recordError;

    loop::WalkOutcome outcome() const { return result.ended().outcome; }
    /// It walked every step asked for: only such walks count in an experiment's means.
    bool walked() const { return ran && outcome() == loop::WalkOutcome::Walked; }
    double xnRms() const { return summary.value("xn_rms").toDouble(); }
    double nmRmsDeg() const { return summary.value("nm_rms").toDouble(); }
};

/// "0.07" for 0.07, "2" for 2: locale-free, as short as it reads back, for session labels.
std::string labelNumber(double v);

class Experiment {
public:
    /// Makes the sessions' folder (or a temporary one). Throws ExperimentIoError.
    explicit Experiment(ExperimentSetup setup);

    const ExperimentSetup& setup() const { return setup_; }
    const std::string& name() const { return setup_.name; }
    /// "human", "designed" or "recorded" (a gait file on the designed CoM path).
    QString gaitKind() const;
    /// The parameters every walk starts from (the defaults: the paper's α_e and eq. 11).
    loop::ParameterSet defaults() const;

    /// Called on the thread that called run(), once per walk as it ends.
    void onProgress(std::function<void(const WalkProgress&)> f) { progress_ = std::move(f); }
    /// Called on the thread that calls run(), before its walks start: walks in all so far.
    void onPlanned(std::function<void(int total)> f) { planned_ = std::move(f); }
    /// Ask it to stop (from any thread).
    CancelToken& cancel() { return cancel_; }

    /// Walks `jobs` on setup().workers workers and returns their records in the order of
    /// `jobs`; runs an event loop on the calling thread meanwhile. Refuses (ExperimentIoError,
    /// before any walk) a job whose session exists already. Once cancelled, no further walk
    /// starts (their records have ran false).
    std::vector<WalkRecord> run(const std::vector<WalkJob>& jobs);

    /// A cancel came: the walks under way ended Interrupted; the others did not start.
    bool interrupted() const { return cancel_.isRequested(); }
    std::string sessionPath(const std::string& label) const;
    /// The sessions run() recorded, in the order asked.
    const std::vector<std::string>& recordedSessions() const { return recorded_; }
    const std::string& folder() const { return folder_; }
    /// Whether the sessions are kept (a folder was given) or thrown away with a temporary one.
    bool keepsSessions() const { return !temporary_; }
    /// Exit status: 130 when interrupted, 0 when every walk walked, else the first other
    /// walk's in the order asked (loop::exitCode), 5 when one could not be recorded.
    int status() const;
    /// Members of every experiment's JSON object: its name, the software's version, the seeds,
    /// the steps, the gait, the sessions' folder, whether it was interrupted.
    QJsonObject header() const;
    /// header() with `members` after it: the one JSON object of `zmpctl experiment --json`.
    QJsonObject withHeader(const QJsonObject& members) const;
    /// The session of `label` as JSON: its path when kept, else null.
    QJsonValue sessionJson(const std::string& label) const;
    /// A walk of a table's cell as JSON: {seed, ended, steps_done, xn_rms, nm_rms_deg, session}.
    QJsonObject walkJson(const WalkJob& job, const WalkRecord& record) const;

private:
    WalkRecord walkOne(const WalkJob& job);

    ExperimentSetup setup_;
    std::unique_ptr<QTemporaryDir> temporary_;
    std::string folder_;
    CancelToken cancel_;
    std::function<void(const WalkProgress&)> progress_;
    std::function<void(int)> planned_;
    int total_ = 0;
    int done_ = 0;
    int status_ = 0;
    std::vector<std::string> recorded_;
};

} // namespace zmp::experiment
