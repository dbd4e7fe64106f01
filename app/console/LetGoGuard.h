#pragma once

#include "session/LoopSample.h"

#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QPushButton>
#include <QTimer>

#include <functional>

class QWidget;

namespace zmp::app {

class ConsoleSession;

/// The asking before the console lets go of a robot that it commands. Closing the window,
/// Quit and Disconnect while the robot stands, walks or finishes its step first ask; whatever
/// the answer to go ahead, the session's disconnect puts the robot on hold and closes the link
/// only once the robot reports its hold (loop::BalanceLoop::disconnectLink, the one home of
/// that rule). Cancelled, nothing changes. The question is not modal: the emergency stop stays
/// within reach while it is open, and it follows the robot's state while it is open (walking,
/// then holding after Esc: it says so, and what going ahead does now); once nothing is held or
/// commanded any more (the link went) it closes. With no robot commanded nothing is asked.
class LetGoGuard : public QObject {
    Q_OBJECT
public:
    LetGoGuard(ConsoleSession& session, QWidget& window);

    /// The Disconnect button's and menu's request: asks first when the robot is commanded.
    void requestDisconnect();
    /// The connection panel's Connect to another target: asks first when the robot is
    /// commanded; `switchTarget` (which holds the robot before the old link closes) runs once the
    /// operator confirms, or at once when nothing is commanded.
    void requestSwitch(std::function<void()> switchTarget);
    /// From the window's closeEvent: true when the window may close now; otherwise the question
    /// is open (or the hold is under way) and the window is closed again once the link is.
    bool allowClose();
    /// The question on screen, or null.
    QMessageBox* question() const { return question_; }

    /// How long after the operator's go-ahead the window closes even if the loop never said
    /// it disconnected: only for a loop that is stuck, since the loop's own bounds end the wait
    /// (BalanceLoop::kHoldBeforeClose_periods of the robot's frames, or kHoldSilence_ms without
    /// one). Well above them, so that a slow machine's frames are waited for.
    static constexpr int kCloseBackstop_ms = 15000;

private:
    /// What the operator asked for, which the question is about.
    enum class Request { Disconnect, Switch, Quit };

    bool commanding() const;
    /// Asks about `request` in the robot's present state; `goAhead` runs when the operator
    /// confirms.
    void ask(Request request, std::function<void()> goAhead);
    /// The open question's text and its confirming button for the state now; closes it when
    /// the robot is neither commanded nor holding.
    void updateQuestion();
    void disconnectNow();
    void quitAfterHold();
    void closeAfterHold();

    ConsoleSession& session_;
    QWidget& window_;
    session::LoopState state_ = session::LoopState::Disconnected;
    QPointer<QMessageBox> question_;
    QPointer<QPushButton> confirm_;
    Request request_ = Request::Quit;
    bool closing_ = false;  ///< the operator confirmed quitting: closes once disconnected
    bool mayClose_ = false; ///< the link is closed: the window's close goes through
    QTimer backstop_;
};

} // namespace zmp::app
