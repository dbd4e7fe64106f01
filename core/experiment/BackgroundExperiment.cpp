#include "BackgroundExperiment.h"

#include "ExperimentError.h"

namespace zmp::experiment {

BackgroundExperiment::BackgroundExperiment(ExperimentSetup setup, Body body, QObject* parent)
    : QObject(parent)
    , setup_(std::move(setup))
    , body_(std::move(body)) {}

BackgroundExperiment::~BackgroundExperiment() {
    if (thread_) {
        cancel();
        thread_->wait();
    }
}

void BackgroundExperiment::start() {
    if (experiment_) {
        return;
    }
    try {
        experiment_ = std::make_unique<Experiment>(setup_);
    } catch (const std::exception& e) {
        const QString why = QString::fromUtf8(e.what());
        QMetaObject::invokeMethod(
            this, [this, why] { emit finished(false, why); }, Qt::QueuedConnection);
        return;
    }
    // Called on the walks' caller thread (the one below); the signal crosses to ours queued.
    experiment_->onProgress([this](const WalkProgress& p) {
        emit progressed(QString::fromStdString(progressText(p)), p.done, p.total);
    });
    thread_.reset(QThread::create([this] {
        try {
            report_ = body_(*experiment_);
            report_.interrupted = experiment_->interrupted();
            report_.status = experiment_->status();
            report_.sessions = experiment_->recordedSessions();
            QJsonObject o = experiment_->header();
            for (auto it = report_.json.begin(); it != report_.json.end(); ++it) {
                o.insert(it.key(), it.value());
            }
            report_.json = o;
        } catch (const std::exception& e) {
            error_ = QString::fromUtf8(e.what());
        }
    }));
    connect(thread_.get(), &QThread::finished, this,
            [this] { emit finished(error_.isEmpty(), error_); });
    thread_->start();
}

void BackgroundExperiment::cancel() {
    if (experiment_) {
        experiment_->cancel().request(QStringLiteral("cancelled"));
    }
}

} // namespace zmp::experiment
