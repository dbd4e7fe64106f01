#include "RerunWiring.h"

#include "DefaultSvr.h"

#include "control/SvrController.h"
#include "control/SvrFiles.h"
#include "loop/BalanceParameters.h"
#include "session/SessionError.h"
#include "session/SessionReader.h"
#include "widgets/FileChooser.h"
#include "widgets/Notice.h"
#include "widgets/RerunDialog.h"

#include <QAction>
#include <QDialog>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

namespace zmp::app {

namespace {

// At most this many points per curve: a one-hour session is drawn from every 18th sample.
constexpr std::uint64_t kMaxPoints = 20000;

std::string localPath(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

widgets::ControllerPanel::Model defaultModel() {
    const auto path = defaultSvrModelPath();
    if (!path) {
        return nullptr;
    }
    try {
        return std::make_shared<const control::LoadedSvr>(control::loadSvr(*path));
    } catch (const std::exception&) {
        return nullptr; // the panel shows none loaded; a model can be chosen
    }
}

QString describe(const widgets::RerunDialog::Choice& choice) {
    QStringList parts;
    for (const auto& [name, value] : choice.values) {
        parts << QStringLiteral("%1 %2").arg(QString::fromStdString(name)).arg(value);
    }
    for (const auto& [name, value] : choice.choices) {
        parts << QStringLiteral("%1 %2").arg(QString::fromStdString(name),
                                             QString::fromStdString(value));
    }
    return parts.isEmpty() ? QObject::tr("nothing (the recorded parameters)")
                           : parts.join(QStringLiteral(", "));
}

} // namespace

QAction* RerunWiring::addToSessionsMenu(QMenu* menu, QWidget* window,
                                        const robot::RobotDescription& robot) {
    auto* action = menu->addAction(tr("&Re-run with other parameters…"));
    action->setObjectName("actionRerunSession");
    QObject::connect(action, &QAction::triggered, window, [window, robot] {
        widgets::chooseFile(
            window, {tr("Re-run a session"), QString(), tr("Sessions (*.db);;All files (*)")},
            [window, robot](const QString& path) { open(window, path, robot); });
    });
    return action;
}

QAction* RerunWiring::addToReplay(QMainWindow& replay, const QString& path,
                                  const robot::RobotDescription& robot) {
    auto* menu = replay.menuBar()->addMenu(tr("&Session"));
    auto* action = menu->addAction(tr("&Re-run with other parameters…"));
    action->setObjectName("actionRerunReplayed");
    QWidget* window = &replay;
    QObject::connect(action, &QAction::triggered, window,
                     [window, path, robot] { open(window, path, robot); });
    return action;
}

RerunWiring* RerunWiring::open(QWidget* window, const QString& path,
                               const robot::RobotDescription& robot) {
    std::optional<loop::ParameterSet> recorded;
    try {
        session::SessionReader reader(localPath(path));
        loop::WhatIfRun check(reader, robot, {}); // refuses what cannot be re-run, saying why
        const auto model = loop::makeBalanceParameterModel();
        recorded = loop::ParameterSet::defaults(model).withValues(
            loop::parametersFromJson(*model, reader.parameterSets().front().parameters));
    } catch (const std::exception& e) {
        widgets::showNotice(window, QMessageBox::Warning, tr("Re-run"),
                            tr("%1 cannot be re-run: %2").arg(path, QString::fromUtf8(e.what())),
                            QStringLiteral("rerunRefused"));
        return nullptr;
    }
    auto* wiring = new RerunWiring(window, path, robot);
    wiring->dialog_ = new widgets::RerunDialog(*recorded, robot, defaultModel(),
                                               QFileInfo(path).fileName(), window);
    wiring->dialog_->setAttribute(Qt::WA_DeleteOnClose);
    connect(wiring->dialog_, &widgets::RerunDialog::rerunAsked, wiring, &RerunWiring::run);
    connect(wiring->dialog_, &widgets::RerunDialog::cancelAsked, wiring,
            [wiring] { wiring->cancel_ = true; });
    connect(wiring->dialog_, &QObject::destroyed, wiring, &QObject::deleteLater);
    wiring->dialog_->show();
    return wiring;
}

RerunWiring::RerunWiring(QWidget* window, QString path, robot::RobotDescription robot)
    : QObject(window)
    , window_(window)
    , path_(std::move(path))
    , robot_(std::move(robot)) {
    progress_ = new QTimer(this);
    progress_->setInterval(100);
    connect(progress_, &QTimer::timeout, this, &RerunWiring::showProgress);
}

RerunWiring::~RerunWiring() {
    if (worker_) {
        cancel_ = true; // it stops at the next sample
        worker_->wait();
    }
}

void RerunWiring::run() {
    if (worker_ || !dialog_ || !dialog_->choice()) {
        return;
    }
    const widgets::RerunDialog::Choice& choice = *dialog_->choice();
    loop::RerunSettings settings;
    settings.values = choice.values;
    settings.choices = choice.choices;
    if (choice.svr) {
        settings.svr = std::make_shared<control::SvrController>(
            choice.svr->model, choice.svr->scaling, choice.svr->features);
    }
    changed_ = describe(choice);
    cancel_ = false;
    done_ = 0;
    result_.reset();
    error_.clear();
    trace_ = {};
    worker_ = QThread::create([this, settings = std::move(settings)] {
        try {
            // Its own reader: an SQLite connection belongs to the thread that uses it.
            session::SessionReader reader(localPath(path_));
            loop::WhatIfRun rerun(reader, robot_, settings);
            total_ = reader.summary().samples;
            const std::uint64_t stride = std::max<std::uint64_t>(1, total_ / kMaxPoints + 1);
            std::optional<double> t0;
            result_ = rerun.run([&](const loop::RerunSample& s) {
                const std::uint64_t n = done_.fetch_add(1);
                if (n % stride == 0) {
                    t0 = t0.value_or(s.recorded.robotTime_s);
                    trace_.t_s.push_back(s.recorded.robotTime_s - *t0);
                    trace_.zmp_m.push_back(s.recorded.xZmp_m);
                    trace_.refRecorded_m.push_back(s.recorded.xZmpRef_m);
                    trace_.refRerun_m.push_back(s.rerun.xZmpRef_m);
                    trace_.correctionRecorded_rad.push_back(s.recorded.correction_rad);
                    trace_.correctionRerun_rad.push_back(s.rerun.correction_rad);
                }
                return !cancel_.load();
            });
        } catch (const std::exception& e) {
            error_ = e.what();
        }
    });
    connect(worker_, &QThread::finished, this, &RerunWiring::onDone);
    dialog_->setRunning(true);
    dialog_->setMessage(tr("Re-running…"), false);
    progress_->start();
    worker_->start();
}

void RerunWiring::showProgress() {
    if (dialog_ && worker_) {
        dialog_->setMessage(tr("Re-running: %1 samples done").arg(done_.load()), false);
    }
}

void RerunWiring::onDone() {
    progress_->stop();
    worker_->deleteLater();
    worker_ = nullptr;
    if (!dialog_) {
        emit finished(false);
        return;
    }
    dialog_->setRunning(false);
    if (!error_.empty() || !result_) {
        dialog_->setMessage(tr("Not re-run: %1").arg(QString::fromStdString(error_)), true);
        emit finished(false);
        return;
    }
    if (result_->cancelled) {
        dialog_->setMessage(tr("Cancelled after %1 of %2 samples: nothing is shown")
                                .arg(result_->samples)
                                .arg(total_),
                            false);
        emit finished(false);
        return;
    }
    const loop::RerunResult& r = *result_;
    QString note = tr("OPEN LOOP re-run of %1: the robot's motion is the recorded one, only what "
                      "the pipeline computes is re-run. Changed: %2. %3 samples, %4 with the "
                      "recorded correction and commands bit for bit.")
                       .arg(QFileInfo(path_).fileName(), changed_)
                       .arg(r.samples)
                       .arg(r.identicalSamples);
    for (const std::string& w : r.warnings) {
        note += QStringLiteral(" ") + QString::fromStdString(w) + QStringLiteral(".");
    }
    auto* window = new QDialog(window_);
    window->setObjectName("rerunComparisonWindow");
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->setWindowTitle(
        tr("Re-run of %1 (open loop) — recorded vs re-run").arg(QFileInfo(path_).fileName()));
    auto* layout = new QVBoxLayout(window);
    auto* comparison = new widgets::RunComparison(window);
    comparison->setRuns(trace_, r.recorded, r.rerun, note);
    layout->addWidget(comparison);
    window->resize(1000, 680);
    window->show();
    comparison_ = window;
    dialog_->setMessage(tr("Re-run shown: XN_RMS %1 recorded, %2 re-run")
                            .arg(r.recorded.xnRms, 0, 'f', 4)
                            .arg(r.rerun.xnRms, 0, 'f', 4),
                        false);
    emit finished(true);
}

} // namespace zmp::app
