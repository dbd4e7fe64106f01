#include "BackgroundExperiment.h"

namespace zmp::experiment {

BackgroundExperiment::BackgroundExperiment(ExperimentSetup setup, ExperimentBody body,
                                           QObject* parent)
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
    // Both are called on the thread below; the signals cross to ours queued.
    experiment_->onPlanned([this](int total) { emit planned(total); });
    experiment_->onProgress([this](const WalkProgress& p) {
        emit progressed(QString::fromStdString(progressText(p)), p.done, p.total);
    });
    thread_.reset(QThread::create([this] {
        try {
            report_ = body_(*experiment_);
            report_.json = experiment_->withHeader(report_.json);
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
