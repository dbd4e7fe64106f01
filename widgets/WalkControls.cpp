#include "widgets/WalkControls.h"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>

namespace zmp::widgets {

namespace {

QString stateName(session::LoopState s) {
    switch (s) {
    case session::LoopState::Disconnected:
        return QObject::tr("Disconnected");
    case session::LoopState::Connected:
        return QObject::tr("Connected");
    case session::LoopState::Standing:
        return QObject::tr("Standing");
    case session::LoopState::Walking:
        return QObject::tr("Walking");
    case session::LoopState::Stopping:
        return QObject::tr("Stopping (finishing the step)");
    case session::LoopState::Holding:
        return QObject::tr("Holding");
    }
    return {};
}

} // namespace

WalkControls::WalkControls(QWidget* parent)
    : QWidget(parent) {
    setObjectName("walkControls");
    auto* grid = new QGridLayout(this);
    stateLabel_ = new QLabel(this);
    stateLabel_->setObjectName("stateLabel");
    QFont bold = stateLabel_->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.3);
    stateLabel_->setFont(bold);
    reasonLabel_ = new QLabel(this);
    reasonLabel_->setObjectName("reasonLabel");
    reasonLabel_->setWordWrap(true);
    grid->addWidget(stateLabel_, 0, 0, 1, 3);
    grid->addWidget(reasonLabel_, 1, 0, 1, 3);

    connect_ = button(tr("Connect"), "connectButton");
    disconnect_ = button(tr("Disconnect"), "disconnectButton");
    stand_ = button(tr("Stand"), "standButton");
    walk_ = button(tr("Walk"), "walkButton");
    stop_ = button(tr("Stop"), "stopButton");
    resume_ = button(tr("Resume"), "resumeButton");
    emergency_ = button(tr("EMERGENCY STOP (Esc)"), "emergencyButton");
    emergency_->setStyleSheet(
        QStringLiteral("background: #c62828; color: white; font-weight: bold; padding: 8px"));
    steps_ = new QSpinBox(this);
    steps_->setObjectName("stepsBox");
    steps_->setRange(0, 1000);
    steps_->setValue(4); // the paper's experiments: four steps
    steps_->setSpecialValueText(tr("until stopped"));
    steps_->setSuffix(tr(" steps"));

    grid->addWidget(connect_, 2, 0);
    grid->addWidget(disconnect_, 2, 1);
    grid->addWidget(stand_, 3, 0);
    grid->addWidget(resume_, 3, 1);
    grid->addWidget(walk_, 4, 0);
    grid->addWidget(steps_, 4, 1);
    grid->addWidget(stop_, 5, 0, 1, 2);
    grid->addWidget(emergency_, 6, 0, 1, 2);

    QObject::connect(connect_, &QPushButton::clicked, this, &WalkControls::connectRequested);
    QObject::connect(disconnect_, &QPushButton::clicked, this, &WalkControls::disconnectRequested);
    QObject::connect(stand_, &QPushButton::clicked, this, &WalkControls::standRequested);
    QObject::connect(walk_, &QPushButton::clicked, this,
                     [this] { emit walkRequested(steps_->value()); });
    QObject::connect(stop_, &QPushButton::clicked, this, &WalkControls::stopRequested);
    QObject::connect(resume_, &QPushButton::clicked, this, &WalkControls::resumeRequested);
    QObject::connect(emergency_, &QPushButton::clicked, this,
                     &WalkControls::emergencyStopRequested);
    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    esc->setContext(Qt::ApplicationShortcut);
    QObject::connect(esc, &QShortcut::activated, this, &WalkControls::emergencyStopRequested);
    setState(state_, {});
}

QPushButton* WalkControls::button(const QString& text, const char* name) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(QString::fromLatin1(name));
    return b;
}

void WalkControls::setState(session::LoopState state, const QString& reason) {
    state_ = state;
    stateLabel_->setText(stateName(state));
    reasonLabel_->setText(reason);
    updateEnabled();
}

void WalkControls::updateEnabled() {
    using S = session::LoopState;
    connect_->setEnabled(state_ == S::Disconnected);
    disconnect_->setEnabled(state_ != S::Disconnected);
    stand_->setEnabled(state_ == S::Connected);
    walk_->setEnabled(state_ == S::Standing);
    steps_->setEnabled(state_ == S::Standing);
    stop_->setEnabled(state_ == S::Walking);
    resume_->setEnabled(state_ == S::Holding);
    emergency_->setEnabled(state_ != S::Disconnected);
}

} // namespace zmp::widgets
