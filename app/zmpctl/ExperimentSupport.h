#pragma once
// What zmpctl experiment table1 and table2 share (docs/results.md): the options every
// experiment takes, where its sessions go, the spread over seeds, progress on stderr, and
// eqs. 9-10 on a recorded walk.

#include "CliOptions.h"
#include "ExperimentWalk.h"
#include "TerminationSignals.h"

#include "estimation/SwingEstimate.h"
#include "loop/GaitFile.h"
#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"

#include <QJsonObject>
#include <QTemporaryDir>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace zmp::control {
class SvrController;
}

namespace zmp::cli {

/// Mean and sample standard deviation over seeds (no deviation from one value).
struct Spread {
    double mean = 0;
    std::optional<double> sd;
    int n = 0;
};
Spread spreadOf(std::span<const double> values);
QJsonObject toJson(const Spread& s);
/// "0.203 ± 0.012" (no ± from one value; "-" from none), `precision` decimals.
QString spreadText(const Spread& s, int precision);

/// --seeds, --steps, --json, --output, --gait, --gait-file, --model, --scaling.
void addExperimentOptions(CliParser& parser);

/// The run every experiment makes, from its options.
class Experiment {
public:
    /// `stepLengths`: every B the experiment walks (the gait is checked against each);
    /// `needsSvr`: the default model (or --model) is loaded.
    Experiment(const CliParser& parser, std::string name, std::span<const double> stepLengths,
               bool needsSvr);

    const std::vector<std::uint64_t>& seeds() const { return seeds_; }
    int steps() const { return steps_; }
    bool json() const { return json_; }
    const robot::RobotDescription& robot() const { return robot_; }
    const loop::GaitFile& gait() const { return gait_; }
    /// "human", "designed" or "recorded" (a gait file on the designed CoM path).
    QString gaitKind() const;
    /// The parameters every walk starts from (the defaults: the paper's α_e and eq. 11).
    loop::ParameterSet defaults() const;
    /// How many walks the experiment makes in all, for the progress lines.
    void setTotal(int walks) { total_ = walks; }

    /// Walks one configuration with `seed`, recorded as `label`.db in the output folder;
    /// prints a progress line on stderr. Throws IoFailure when the recording cannot be made.
    ExperimentWalk walk(const loop::ParameterSet& parameters, std::uint64_t seed,
                        const std::string& label);
    /// A SIGINT or SIGTERM came: the walk under way ended Interrupted; stop the batch.
    bool interrupted() const { return interrupted_; }
    /// Where walk() put its session.
    std::string sessionPath(const std::string& label) const;
    /// Whether the sessions are kept (--output) or thrown away with a temporary folder.
    bool keepsSessions() const { return !temporary_; }
    /// Exit status: 130 when interrupted, 0 when every walk walked, else the first other
    /// walk's (loop::exitCode).
    int status() const;
    /// "sessions in DIR" on standard output, when they are kept.
    void printSessionsLine() const;
    /// Members of every experiment's JSON object: its name, the software's version, the seeds,
    /// the steps, the gait, the output folder.
    QJsonObject header() const;

private:
    std::string name_;
    std::vector<std::uint64_t> seeds_;
    int steps_ = 4;
    bool json_ = false;
    robot::RobotDescription robot_;
    loop::GaitFile gait_;
    std::shared_ptr<control::SvrController> svr_;
    std::unique_ptr<QTemporaryDir> temporary_;
    std::string folder_;
    app::TerminationSignals terminate_;
    int total_ = 0;
    int done_ = 0;
    bool interrupted_ = false;
    int status_ = 0;
};

/// Eqs. 9-10 on the single-support samples of the walking steps of a recorded session, X_S the
/// robot's (its normalisation). Throws estimation::EstimationError when there are none.
estimation::SwingEstimate swingEstimateOf(const std::string& sessionPath, double xs);

/// "0.07" for 0.07, locale-free, as short as it reads back: for labels.
std::string shortNumber(double v);

} // namespace zmp::cli
