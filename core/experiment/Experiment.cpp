#include "Experiment.h"

#include "ExperimentError.h"
#include "TwinWalk.h"

#include "core/Version.h"
#include "loop/BalanceParameters.h"

#include <QEventLoop>
#include <QJsonArray>
#include <QLocale>
#include <QThread>

#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>

namespace zmp::experiment {

std::string labelNumber(double v) {
    // The shortest text that reads back as v: the value the JSON and the table give (0.45, not
    // a rounding to six digits that two grid points could share).
    return QString::number(v, 'g', QLocale::FloatingPointShortest).toStdString();
}

Experiment::Experiment(ExperimentSetup setup)
    : setup_(std::move(setup)) {
    if (setup_.workers < 1) {
        setup_.workers = 1;
    }
    if (!setup_.folder.empty()) {
        folder_ = setup_.folder;
        std::error_code error;
        std::filesystem::create_directories(folder_, error);
        if (error || !std::filesystem::is_directory(folder_)) {
            throw ExperimentIoError("--output: cannot make the folder " + folder_ +
                                    (error ? ": " + error.message() : std::string()));
        }
    } else {
        temporary_ = std::make_unique<QTemporaryDir>();
        if (!temporary_->isValid()) {
            throw ExperimentIoError("experiment: no temporary folder: " +
                                    temporary_->errorString().toStdString());
        }
        folder_ = temporary_->path().toStdString();
    }
}

QString Experiment::gaitKind() const {
    return setup_.gait.human   ? QStringLiteral("human")
           : setup_.gait.cycle ? QStringLiteral("recorded")
                               : QStringLiteral("designed");
}

loop::ParameterSet Experiment::defaults() const {
    return loop::ParameterSet::defaults(loop::makeBalanceParameterModel());
}

std::string Experiment::sessionPath(const std::string& label) const {
    return (std::filesystem::path(folder_) / (label + ".db")).string();
}

QJsonValue Experiment::sessionJson(const std::string& label) const {
    return keepsSessions() ? QJsonValue(QString::fromStdString(sessionPath(label))) : QJsonValue();
}

QJsonObject Experiment::walkJson(const WalkJob& job, const WalkRecord& record) const {
    return QJsonObject{
        {"seed", static_cast<qint64>(job.seed)},        {"ended", record.summary.value("ended")},
        {"steps_done", record.result.stepsDone()},      {"xn_rms", record.summary.value("xn_rms")},
        {"nm_rms_deg", record.summary.value("nm_rms")}, {"session", sessionJson(job.label)},
    };
}

WalkRecord Experiment::walkOne(const WalkJob& job) {
    TwinWalkSpec spec(job.parameters);
    spec.robot = &setup_.robot;
    spec.gait = setup_.gait;
    spec.svr = setup_.svr;
    spec.seed = job.seed;
    spec.steps = setup_.steps;
    spec.recordPath = sessionPath(job.label);
    spec.experiment = setup_.name;
    TwinWalk w = walkOnTwin(spec, cancel_);
    WalkRecord r;
    r.ran = true;
    r.summary = w.result.toJson();
    r.result = std::move(w.result);
    r.recorded = w.recorded;
    r.recordError = std::move(w.recordError);
    return r;
}

std::vector<WalkRecord> Experiment::run(const std::vector<WalkJob>& jobs) {
    for (const WalkJob& job : jobs) {
        if (std::filesystem::exists(sessionPath(job.label))) {
            // Never written over: an earlier experiment's sessions are kept.
            throw ExperimentIoError("experiment: " + sessionPath(job.label) + " exists already");
        }
    }
    std::vector<WalkRecord> records(jobs.size());
    total_ += static_cast<int>(jobs.size());
    if (planned_) {
        planned_(total_);
    }
    std::atomic<std::size_t> next{0};
    std::mutex failureMutex;
    std::exception_ptr failure;

    // Each worker takes the next job until none is left or the experiment is cancelled; a walk
    // is independent of the others (its own loop, simulator and seed), so its record is the
    // same whichever worker walks it and whenever.
    QObject relay; // on this thread: the workers' reports arrive here, queued, in order
    QEventLoop events;
    const int workers = static_cast<int>(std::min<std::size_t>(
        static_cast<std::size_t>(setup_.workers), std::max<std::size_t>(jobs.size(), 1)));
    int running = workers;
    std::vector<std::unique_ptr<QThread>> threads;
    for (int w = 0; w < workers; ++w) {
        threads.emplace_back(QThread::create([&] {
            for (;;) {
                if (cancel_.isRequested()) {
                    return;
                }
                {
                    std::lock_guard lock(failureMutex);
                    if (failure) {
                        return;
                    }
                }
                const std::size_t i = next.fetch_add(1);
                if (i >= jobs.size()) {
                    return;
                }
                try {
                    records[i] = walkOne(jobs[i]);
                } catch (...) {
                    std::lock_guard lock(failureMutex);
                    if (!failure) {
                        failure = std::current_exception();
                    }
                    return;
                }
                QMetaObject::invokeMethod(
                    &relay,
                    [this, &records, &jobs, i] {
                        const WalkRecord& r = records[i];
                        ++done_;
                        WalkProgress p;
                        p.done = done_;
                        p.total = total_;
                        p.label = jobs[i].label;
                        p.seed = jobs[i].seed;
                        p.outcome = r.outcome();
                        p.stepsDone = r.result.stepsDone();
                        p.steps = setup_.steps;
                        p.xnRms = r.summary.value("xn_rms").toDouble(NAN);
                        p.nmRmsDeg = r.summary.value("nm_rms").toDouble(NAN);
                        p.recorded = r.recorded;
                        if (progress_) {
                            progress_(p);
                        }
                    },
                    Qt::QueuedConnection);
            }
        }));
        QObject::connect(threads.back().get(), &QThread::finished, &relay, [&] {
            if (--running == 0) {
                events.quit();
            }
        });
    }
    for (auto& t : threads) {
        t->start();
    }
    events.exec();
    for (auto& t : threads) {
        t->wait();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    for (std::size_t i = 0; i < records.size(); ++i) {
        const WalkRecord& r = records[i];
        if (!r.ran) {
            continue;
        }
        if (r.recorded) {
            recorded_.push_back(sessionPath(jobs[i].label));
        }
        if (status_ == 0 && r.outcome() != loop::WalkOutcome::Walked) {
            status_ = loop::exitCode(r.outcome());
        }
        if (status_ == 0 && !r.recorded) {
            status_ = 5; // the recording could not be written (zmpctl's file error)
        }
    }
    return records;
}

int Experiment::status() const {
    return interrupted() ? loop::exitCode(loop::WalkOutcome::Interrupted) : status_;
}

QJsonObject Experiment::header() const {
    QJsonArray seeds;
    for (auto s : setup_.seeds) {
        seeds.append(static_cast<qint64>(s));
    }
    const auto& gait = setup_.gait;
    return QJsonObject{
        {"experiment", QString::fromStdString(setup_.name)},
        {"software_version", QString::fromUtf8(kVersion)},
        {"seeds", seeds},
        {"steps", setup_.steps},
        {"gait", gaitKind()},
        {"gait_file", gait.cycle ? QJsonValue(QString::fromStdString(gait.label())) : QJsonValue()},
        {"sessions", keepsSessions() ? QJsonValue(QString::fromStdString(folder_)) : QJsonValue()},
        {"interrupted", interrupted()},
    };
}

QJsonObject Experiment::withHeader(const QJsonObject& members) const {
    QJsonObject o = header();
    for (auto it = members.begin(); it != members.end(); ++it) {
        o.insert(it.key(), it.value());
    }
    return o;
}

} // namespace zmp::experiment
