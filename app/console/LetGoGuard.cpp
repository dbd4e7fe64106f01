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
                updateQuestion();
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
    ask(Request::Disconnect, [this] { disconnectNow(); });
}

void LetGoGuard::requestSwitch(std::function<void()> switchTarget) {
    if (!commanding()) {
        switchTarget();
        return;
    }
    ask(Request::Switch, std::move(switchTarget));
}

bool LetGoGuard::allowClose() {
    if (mayClose_ || (!commanding() && !closing_)) {
        return true; // nothing commanded: the session's end closes the link (robot left as is)
    }
    if (!closing_) {
        ask(Request::Quit, [this] { quitAfterHold(); });
    }
    return false;
}

void LetGoGuard::ask(Request request, std::function<void()> goAhead) {
    if (question_) {
        question_->raise();
        return;
    }
    auto* box = new QMessageBox(QMessageBox::Warning, tr("The robot is commanded"), QString(),
                                QMessageBox::NoButton, &window_);
    box->setObjectName("letGoQuestion");
    box->setWindowModality(Qt::NonModal); // the emergency stop stays within reach
    box->setAttribute(Qt::WA_DeleteOnClose);
    auto* go = box->addButton(QString(), QMessageBox::AcceptRole);
    go->setObjectName("letGoConfirm");
    auto* cancel = box->addButton(QMessageBox::Cancel);
    cancel->setObjectName("letGoCancel");
    box->setDefaultButton(cancel);
    connect(go, &QPushButton::clicked, this, std::move(goAhead));
    question_ = box;
    confirm_ = go;
    request_ = request;
    updateQuestion();
    box->show();
}

void LetGoGuard::updateQuestion() {
    if (!question_) {
        return;
    }
    using S = session::LoopState;
    if (!commanding() && state_ != S::Holding) {
        question_->close(); // nothing commanded or held any more: nothing to ask about
        return;
    }
    // What going ahead does, for the request asked about and the state the robot is in now:
    // commanded, it is put on hold first; holding (Esc while the question was open), it stays so.
    const bool held = state_ == S::Holding;
    struct Words {
        QString doing;  ///< "Quitting"
        QString closes; ///< "the console closes"
        QString verb;   ///< "quit"
    };
    const Words words =
        request_ == Request::Quit ? Words{tr("Quitting"), tr("the console closes"), tr("quit")}
        : request_ == Request::Switch
            ? Words{tr("Connecting to another target"), tr("the link closes"), tr("connect")}
            : Words{tr("Disconnecting"), tr("the link closes"), tr("disconnect")};
    const QString what =
        held ? tr("%1 leaves it holding.").arg(words.doing)
             : tr("%1 puts it on hold first; %2 once the robot reports that it holds.")
                   .arg(words.doing, words.closes);
    const QString confirm = held ? words.verb.left(1).toUpper() + words.verb.mid(1)
                                 : tr("Hold the robot and %1").arg(words.verb);
    QString robot;
    switch (state_) {
    case S::Standing:
        robot = tr("The robot is standing.");
        break;
    case S::Holding:
        robot = tr("The robot is holding now.");
        break;
    default: // walking, or finishing its step
        robot = tr("The robot is walking.");
        break;
    }
    question_->setWindowTitle(held ? tr("The robot is holding") : tr("The robot is commanded"));
    question_->setText(robot + QLatin1Char(' ') + what);
    if (confirm_) {
        confirm_->setText(confirm);
    }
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
