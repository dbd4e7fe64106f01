#include "ExperimentSupport.h"

#include "DefaultSvr.h"
#include "GaitOption.h"
#include "WalkOptions.h"

#include "control/Errors.h"
#include "control/SvrController.h"
#include "core/Version.h"
#include "estimation/EstimationError.h"
#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "session/SessionReader.h"

#include <QDir>
#include <QJsonArray>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace zmp::cli {

Spread spreadOf(std::span<const double> values) {
    Spread s;
    s.n = static_cast<int>(values.size());
    if (values.empty()) {
        return s;
    }
    double sum = 0;
    for (double v : values) {
        sum += v;
    }
    s.mean = sum / s.n;
    if (s.n > 1) {
        double squares = 0;
        for (double v : values) {
            squares += (v - s.mean) * (v - s.mean);
        }
        s.sd = std::sqrt(squares / (s.n - 1));
    }
    return s;
}

QJsonObject toJson(const Spread& s) {
    return QJsonObject{{"mean", s.n > 0 ? QJsonValue(s.mean) : QJsonValue()},
                       {"sd", s.sd ? QJsonValue(*s.sd) : QJsonValue()},
                       {"n", s.n}};
}

QString spreadText(const Spread& s, int precision) {
    if (s.n == 0) {
        return QStringLiteral("-");
    }
    QString text = QString::number(s.mean, 'f', precision);
    if (s.sd) {
        text += QStringLiteral(" ± ") + QString::number(*s.sd, 'f', precision);
    }
    return text;
}

std::string shortNumber(double v) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << v;
    return out.str();
}

void addExperimentOptions(CliParser& parser) {
    parser.addOption({"seeds",
                      "Walks per configuration, with the simulator's seeds 1..N "
                      "(default 1).",
                      "n"});
    parser.addOption({"steps", "Steps per walk (default 4, as the paper's).", "n"});
    parser.addOption({"json", "The table as one JSON object."});
    parser.addOption({"output",
                      "Record every walk as a session in this folder (made if missing; an "
                      "existing session file is never written over). Default: a temporary "
                      "folder, removed at the end.",
                      "dir"});
    addGaitOptions(parser);
    parser.addOption({"model",
                      "SVR model (libsvm format) for the SVR walks (default: "
                      "resources/control/default-svr.model).",
                      "file"});
    parser.addOption({"scaling", "svm-scale -s file of the model's features.", "file"});
}

Experiment::Experiment(const CliParser& parser, std::string name,
                       std::span<const double> stepLengths, bool needsSvr)
    : name_(std::move(name))
    , robot_(robot::paperRobot()) {
    const auto seeds = parser.integer("seeds", 1, 1, 1000);
    for (long long s = 1; s <= seeds; ++s) {
        seeds_.push_back(static_cast<std::uint64_t>(s));
    }
    steps_ = static_cast<int>(parser.integer("steps", 4, 1, 100));
    json_ = parser.isSet("json");
    // The designed gait by default: the human one (the paper's robot's) falls at 0.12 m / 2.9 s
    // on the simulated robot with every controller (docs/results.md).
    gait_ = gaitFrom(parser, robot_, stepLengths);
    if (needsSvr) {
        svr_ = svrFrom(parser);
    }
    if (parser.isSet("output")) {
        folder_ = parser.value("output").toStdString();
        std::error_code error;
        std::filesystem::create_directories(folder_, error);
        if (error || !std::filesystem::is_directory(folder_)) {
            throw IoFailure("--output: cannot make the folder " + folder_ +
                            (error ? ": " + error.message() : std::string()));
        }
    } else {
        temporary_ = std::make_unique<QTemporaryDir>();
        if (!temporary_->isValid()) {
            throw IoFailure("experiment: no temporary folder: " +
                            temporary_->errorString().toStdString());
        }
        folder_ = temporary_->path().toStdString();
    }
}

QString Experiment::gaitKind() const {
    return gait_.human   ? QStringLiteral("human")
           : gait_.cycle ? QStringLiteral("recorded")
                         : QStringLiteral("designed");
}

loop::ParameterSet Experiment::defaults() const {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel());
}

std::string Experiment::sessionPath(const std::string& label) const {
    return (std::filesystem::path(folder_) / (label + ".db")).string();
}

ExperimentWalk Experiment::walk(const loop::ParameterSet& parameters, std::uint64_t seed,
                                const std::string& label) {
    ExperimentWalkSpec spec(parameters);
    spec.robot = &robot_;
    spec.gait = gait_;
    spec.svr = svr_;
    spec.seed = seed;
    spec.steps = steps_;
    spec.recordPath = sessionPath(label);
    spec.experiment = name_;
    ExperimentWalk w = runExperimentWalk(spec, terminate_);
    ++done_;
    const loop::WalkOutcome outcome = w.result.ended().outcome;
    const QJsonObject summary = w.result.toJson();
    std::fprintf(stderr,
                 "zmpctl experiment %s: [%d/%d] %s seed %llu: %s, %d of %d steps, "
                 "XN_RMS %.3f, NM_RMS %.2f deg%s\n",
                 name_.c_str(), done_, total_, label.c_str(), static_cast<unsigned long long>(seed),
                 loop::machineName(outcome), w.result.stepsDone(), steps_,
                 summary.value("xn_rms").toDouble(NAN), summary.value("nm_rms").toDouble(NAN),
                 w.recorded ? "" : " (not recorded)");
    std::fflush(stderr);
    if (outcome == loop::WalkOutcome::Interrupted) {
        interrupted_ = true;
    }
    if (status_ == 0 && outcome != loop::WalkOutcome::Walked) {
        status_ = loop::exitCode(outcome);
    }
    if (!w.recorded && status_ == 0) {
        status_ = IoError;
    }
    return w;
}

int Experiment::status() const {
    return interrupted_ ? loop::exitCode(loop::WalkOutcome::Interrupted) : status_;
}

void Experiment::printSessionsLine() const {
    if (keepsSessions()) {
        std::printf("sessions in %s\n", folder_.c_str());
    }
}

QJsonObject Experiment::header() const {
    QJsonArray seeds;
    for (auto s : seeds_) {
        seeds.append(static_cast<qint64>(s));
    }
    return QJsonObject{
        {"experiment", QString::fromStdString(name_)},
        {"software_version", QString::fromUtf8(kVersion)},
        {"seeds", seeds},
        {"steps", steps_},
        {"gait", gaitKind()},
        {"gait_file",
         gait_.cycle ? QJsonValue(QString::fromStdString(gait_.label())) : QJsonValue()},
        {"sessions", keepsSessions() ? QJsonValue(QString::fromStdString(folder_)) : QJsonValue()},
        {"interrupted", interrupted_},
    };
}

estimation::SwingEstimate swingEstimateOf(const std::string& sessionPath, double xs) {
    session::SessionReader reader(sessionPath);
    std::vector<estimation::SwingSample> swing;
    reader.forEachSample(session::SampleRange::all(), [&](const session::LoopSample& s) {
        const bool walking =
            s.state == session::LoopState::Walking || s.state == session::LoopState::Stopping;
        if (walking && s.phase == session::SupportPhase::Single) {
            swing.push_back({s.step, s.xZmp_m});
        }
    });
    return estimation::estimateSwing(swing, xs);
}

} // namespace zmp::cli
