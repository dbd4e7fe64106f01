#include "widgets/WalkControls.h"

#include <QAction>
#include <QFontMetrics>
#include <QGridLayout>
#include <QIcon>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>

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

// Red while it can act, unmistakably grey when it cannot (a stylesheet's background would
// otherwise hide the disabled look).
constexpr auto kEmergencyStyle =
    "QPushButton { background: #c62828; color: white; font-weight: bold; padding: 8px;"
    " border: 1px solid #7f0000; border-radius: 3px }"
    "QPushButton:pressed { background: #8e0000 }"
    "QPushButton:disabled { background: #bdbdbd; color: #6d6d6d; border-color: #9e9e9e }";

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
    stateLabel_->setFixedHeight(QFontMetrics(bold).height() + 4);
    stateLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    // Two lines, always: a reason of any length never pushes the buttons down.
    reasonLabel_ = new QLabel(this);
    reasonLabel_->setObjectName("reasonLabel");
    reasonLabel_->setWordWrap(true);
    reasonLabel_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    reasonLabel_->setFixedHeight(2 * reasonLabel_->fontMetrics().lineSpacing() + 2);
    reasonLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    grid->addWidget(stateLabel_, 0, 0, 1, 2);
    grid->addWidget(reasonLabel_, 1, 0, 1, 2);

    connect_ = button(tr("Connect"), "connectButton", "connect");
    disconnect_ = button(tr("Disconnect"), "disconnectButton", "disconnect");
    stand_ = button(tr("Stand"), "standButton", "stand");
    walk_ = button(tr("Walk"), "walkButton", "walk");
    stop_ = button(tr("Stop"), "stopButton", "stop");
    resume_ = button(tr("Resume"), "resumeButton", "resume");
    emergency_ = button(tr("EMERGENCY STOP (Esc, Space)"), "emergencyButton", "emergency");
    emergency_->setStyleSheet(QString::fromLatin1(kEmergencyStyle));
    emergency_->setToolTip(tr("Holds the robot at once. Esc anywhere in the console; Space "
                              "too where it is not typed text"));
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
    actions_ = {actionFor(stand_, tr("&Stand"), QKeySequence(Qt::Key_F5), "actionStand"),
                actionFor(walk_, tr("&Walk"), QKeySequence(Qt::Key_F6), "actionWalk"),
                actionFor(stop_, tr("S&top at the end of the step"), QKeySequence(Qt::Key_F7),
                          "actionStop"),
                actionFor(resume_, tr("&Resume"), QKeySequence(Qt::Key_F8), "actionResume")};
    // The emergency stop's keys are EmergencyStopKeys': shown in the menu, not a shortcut here.
    auto* emergency = new QAction(tr("&Emergency stop") + QStringLiteral("\tEsc, Space"), this);
    emergency->setObjectName("actionEmergencyStop");
    emergency->setIcon(emergency_->icon());
    QObject::connect(emergency, &QAction::triggered, emergency_, &QPushButton::click);
    actions_ << emergency;
    setState(state_, {});
}

QPushButton* WalkControls::button(const QString& text, const char* name, const char* icon) {
    auto* b = new QPushButton(QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(icon))),
                              text, this);
    b->setObjectName(QString::fromLatin1(name));
    // No keyboard focus: the commands' keys are F5-F8, Esc and Space stop; a button that is
    // disabled under the focus would otherwise hand it on and scroll the dock away from the state.
    b->setFocusPolicy(Qt::NoFocus);
    return b;
}

QAction* WalkControls::actionFor(QPushButton* b, const QString& text, const QKeySequence& keys,
                                 const char* name) {
    auto* action = new QAction(text, this);
    action->setObjectName(QString::fromLatin1(name));
    action->setShortcut(keys);
    action->setIcon(b->icon());
    addAction(action); // its keys work wherever this widget's window is active
    QObject::connect(action, &QAction::triggered, b, &QPushButton::click);
    b->setToolTip(tr("%1 (%2)").arg(b->text(), keys.toString(QKeySequence::NativeText)));
    return action;
}

void WalkControls::setState(session::LoopState state, const QString& reason) {
    state_ = state;
    reason_ = reason;
    linkDownInState_ = !linkUp_;
    stateLabel_->setText(stateName(state));
    showReason();
    updateEnabled();
}

void WalkControls::showConnection(const link::ConnectionState& connection) {
    const bool up = connection.phase == link::ConnectionState::Phase::Connected;
    if (up == linkUp_) {
        return;
    }
    linkUp_ = up;
    linkDownInState_ = linkDownInState_ || !up;
    showReason();
}

QString WalkControls::reasonShown() const {
    if (state_ == session::LoopState::Holding && linkUp_ && linkDownInState_) {
        // Still holding (Resume is the operator's), but the loss that caused it is past.
        return tr("The link is up again; holding since: %1").arg(reason_);
    }
    return reason_;
}

void WalkControls::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    showReason();
}

void WalkControls::showReason() {
    // Elided to the two lines it has; the whole reason in its tooltip.
    const QFontMetrics metrics = reasonLabel_->fontMetrics();
    const int width = std::max(reasonLabel_->width(), 50);
    const QString reason = reasonShown();
    reasonLabel_->setText(metrics.elidedText(reason, Qt::ElideRight, 2 * width - 20));
    reasonLabel_->setToolTip(reason);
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
    const QList<QPushButton*> pressed = {stand_, walk_, stop_, resume_, emergency_};
    for (qsizetype i = 0; i < actions_.size() && i < pressed.size(); ++i) {
        actions_[i]->setEnabled(pressed[i]->isEnabled());
    }
}

} // namespace zmp::widgets
