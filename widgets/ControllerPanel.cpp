#include "widgets/ControllerPanel.h"
#include "widgets/FileChooser.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace zmp::widgets {
namespace {

// "default-svr.model", "412 support vectors of the CoM's error and its change, rbf kernel",
// "trained on default-svr-training.csv (9000 rows)": what the model and its sidecar say, a line
// each.
QString describe(const control::LoadedSvr& svr) {
    const QString file = QFileInfo(QString::fromStdString(svr.modelPath.string())).fileName();
    const QString reads = svr.features == control::SvrFeatures::ComError
                              ? QObject::tr("the CoM's error and its change")
                              : QObject::tr("e and Δe");
    QString text = QObject::tr("%1\n%2 support vectors of %3, %4 kernel%5")
                       .arg(file)
                       .arg(svr.model.supportVectorCount())
                       .arg(reads)
                       .arg(QString::fromUtf8(control::toString(svr.model.kernel().type).data()))
                       .arg(svr.scaling ? QString() : QObject::tr(", unscaled features"));
    const auto source = svr.sidecar ? svr.sidecar->get("training.source") : std::nullopt;
    if (source) {
        const auto rows = svr.sidecar->get("training.rows");
        text += QObject::tr("\ntrained on %1%2")
                    .arg(QString::fromStdString(*source),
                         rows ? QObject::tr(" (%1 rows)").arg(QString::fromStdString(*rows))
                              : QString());
    } else {
        text += QObject::tr("\nits training data is not recorded (no sidecar)");
    }
    return text;
}

} // namespace

ControllerPanel::ControllerPanel(QWidget* parent)
    : QWidget(parent) {
    setObjectName("controllerPanel");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    text_ = new QLabel(this);
    text_->setObjectName("svrModelLabel"); // a line each: file, vectors, training data
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    refusal_ = new QLabel(this);
    refusal_->setObjectName("svrRefusalLabel");
    refusal_->setWordWrap(true);
    refusal_->setStyleSheet(QStringLiteral("color: #c02020"));
    refusal_->setVisible(false);
    load_ = new QPushButton(tr("Load SVR model…"), this);
    load_->setObjectName("loadSvrButton");
    load_->setToolTip(tr("A libsvm model with its .scale and .meta beside it (docs/controller.md); "
                         "it is sent with the pending parameters"));
    layout->addWidget(text_);
    layout->addWidget(refusal_);
    layout->addWidget(load_, 0, Qt::AlignLeft);
    connect(load_, &QPushButton::clicked, this, &ControllerPanel::chooseFile);
    updateText();
}

QString ControllerPanel::refusal() const {
    return refusal_->isHidden() ? QString() : refusal_->text();
}

QString ControllerPanel::description() const {
    return text_->text();
}

void ControllerPanel::setRunning(Model model) {
    running_ = std::move(model);
    updateText();
}

bool ControllerPanel::loadModel(const QString& path) {
    try {
        pending_ = std::make_shared<const control::LoadedSvr>(
            control::loadSvr(QFileInfo(path).filesystemFilePath()));
    } catch (const std::exception& e) {
        refusal_->setText(tr("Refused: %1").arg(QString::fromUtf8(e.what())));
        refusal_->setVisible(true);
        return false;
    }
    refusal_->setVisible(false);
    updateText();
    emit pendingChanged();
    return true;
}

void ControllerPanel::chooseFile() {
    widgets::chooseFile(this, {tr("SVR model"), folder_, tr("SVR models (*.model);;All files (*)")},
                        [this](const QString& path) {
                            folder_ = QFileInfo(path).absolutePath();
                            loadModel(path);
                        });
}

void ControllerPanel::pendingApplied() {
    if (pending_) {
        running_ = std::move(pending_);
        pending_.reset();
        updateText();
        emit pendingChanged();
    }
}

void ControllerPanel::revert() {
    refusal_->setVisible(false);
    if (pending_) {
        pending_.reset();
        updateText();
        emit pendingChanged();
    }
}

void ControllerPanel::updateText() {
    QString text = running_ ? tr("SVR model: %1").arg(describe(*running_))
                            : tr("SVR model: none loaded (the SVR choice runs without one)");
    if (pending_) {
        text += QStringLiteral("\n") + tr("Pending: %1").arg(describe(*pending_));
    }
    text_->setText(text);
    text_->setToolTip(running_ ? QString::fromStdString(running_->modelPath.string()) : QString());
}

} // namespace zmp::widgets
