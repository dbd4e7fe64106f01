#include "widgets/GaitSelector.h"
#include "widgets/FileChooser.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

namespace zmp::widgets {

GaitSelector::GaitSelector(QWidget* parent)
    : QWidget(parent) {
    setObjectName("gaitSelector");
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    inUse_ = new QLabel(this);
    inUse_->setObjectName("gaitLabel");
    inUse_->setWordWrap(true);
    inUse_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    designed_ = new QPushButton(tr("Designed"), this);
    designed_->setObjectName("designedGaitButton");
    designed_->setToolTip(tr("Walk the gait designed from the step length and timing"));
    fromFile_ = new QPushButton(tr("From file…"), this);
    fromFile_->setObjectName("gaitFileButton");
    fromFile_->setToolTip(tr("Walk a recorded gait cycle from a CSV file (docs/gait.md)"));
    grid->addWidget(new QLabel(tr("Gait:"), this), 0, 0);
    grid->addWidget(inUse_, 0, 1, 1, 2);
    grid->addWidget(designed_, 1, 1);
    grid->addWidget(fromFile_, 1, 2);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);
    connect(designed_, &QPushButton::clicked, this, &GaitSelector::designedRequested);
    connect(fromFile_, &QPushButton::clicked, this, &GaitSelector::chooseFile);
}

QString GaitSelector::gaitInUse() const {
    return inUse_->text();
}

void GaitSelector::setGaitInUse(const QString& description) {
    inUse_->setText(description);
}

void GaitSelector::setState(session::LoopState state) {
    const bool walking =
        state == session::LoopState::Walking || state == session::LoopState::Stopping;
    designed_->setEnabled(!walking);
    fromFile_->setEnabled(!walking);
}

void GaitSelector::chooseFile() {
    widgets::chooseFile(this,
                        {tr("Gait from file"), folder_, tr("Gait cycles (*.csv);;All files (*)")},
                        [this](const QString& path) {
                            folder_ = QFileInfo(path).absolutePath();
                            emit fileRequested(path);
                        });
}

} // namespace zmp::widgets
