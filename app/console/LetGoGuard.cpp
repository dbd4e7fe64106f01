#include "LetGoGuard.h"

#include "ConsoleSession.h"

#include <QMessageBox>
#include <QPushButton>
#include <QWidget>

namespace zmp::app {

LetGoGuard::LetGoGuard(ConsoleSession& session, QWidget& window)
    : QObject(&window)
    , session_(session)
    , window_(window) {
    connect(session.loop(), &loop::BalanceLoop::stateChanged, this,
            [this](session::LoopState, session::LoopState to, const QString&) {
                state_ = to;
                if (closing_ && to == session::LoopState::Disconnected) {
                    closeAfterHold();
                }
            });
    backstop_.setSingleShot(true);
    connect(&backstop_, &QTimer::timeout, this, &LetGoGuard::closeAfterHold);
}

bool LetGoGuard::commanding() const {
    using S = session::LoopState;
    return state_ == S::Standing || state_ == S::Walking || state_ == S::Stopping;
}

void LetGoGuard::requestDisconnect() {
    if (!commanding()) {
        disconnectNow();
        return;
    }
    ask(tr("The robot is %1. Disconnecting puts it on hold first; the link closes once the "
           "robot reports that it holds.")
            .arg(state_ == session::LoopState::Standing ? tr("standing") : tr("walking")),
        tr("Hold the robot and disconnect"), [this] { disconnectNow(); });
}

void LetGoGuard::requestSwitch(std::function<void()> switchTarget) {
    if (!commanding()) {
        switchTarget();
        return;
    }
    ask(tr("The robot is %1. Connecting to another target puts it on hold first; the link "
           "closes once the robot reports that it holds.")
            .arg(state_ == session::LoopState::Standing ? tr("standing") : tr("walking")),
        tr("Hold the robot and connect"), std::move(switchTarget));
}

bool LetGoGuard::allowClose() {
    if (mayClose_ || (!commanding() && !closing_)) {
        return true; // nothing commanded: the session's end closes the link (robot left as is)
    }
    if (!closing_) {
        ask(tr("The robot is %1. Quitting puts it on hold first; the console closes once the "
               "robot reports that it holds.")
                .arg(state_ == session::LoopState::Standing ? tr("standing") : tr("walking")),
            tr("Hold the robot and quit"), [this] { quitAfterHold(); });
    }
    return false;
}

void LetGoGuard::ask(const QString& text, const QString& confirm, std::function<void()> goAhead) {
    if (question_) {
        question_->raise();
        return;
    }
    auto* box = new QMessageBox(QMessageBox::Warning, tr("The robot is commanded"), text,
                                QMessageBox::NoButton, &window_);
    box->setObjectName("letGoQuestion");
    box->setWindowModality(Qt::NonModal); // the emergency stop stays within reach
    box->setAttribute(Qt::WA_DeleteOnClose);
    auto* go = box->addButton(confirm, QMessageBox::AcceptRole);
    go->setObjectName("letGoConfirm");
    auto* cancel = box->addButton(QMessageBox::Cancel);
    cancel->setObjectName("letGoCancel");
    box->setDefaultButton(cancel);
    connect(go, &QPushButton::clicked, this, std::move(goAhead));
    question_ = box;
    box->show();
}

void LetGoGuard::disconnectNow() {
    session_.disconnectLink(); // holds first while commanding (BalanceLoop::disconnectLink)
}

void LetGoGuard::quitAfterHold() {
    closing_ = true;
    if (state_ == session::LoopState::Disconnected) {
        closeAfterHold(); // the link went meanwhile: nothing left to hold
        return;
    }
    backstop_.start(kCloseBackstop_ms);
    session_.disconnectLink(); // the window closes on its Disconnected (or the backstop)
}

void LetGoGuard::closeAfterHold() {
    backstop_.stop();
    mayClose_ = true;
    window_.close();
}

} // namespace zmp::app
