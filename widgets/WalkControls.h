#pragma once

#include "link/ConnectionState.h"
#include "session/LoopSample.h"

#include <QKeySequence>
#include <QList>
#include <QWidget>

class QAction;
class QLabel;
class QPushButton;
class QSpinBox;

namespace zmp::widgets {

/// The operator's commands to the balance loop, enabled only where the loop's state allows
/// them, and the state with its reason. Each command is also an action with its shortcut (for
/// the window's Robot menu; the buttons' tooltips name the keys). The emergency stop's keys
/// (Esc, Space) are the application's (EmergencyStopKeys), not this widget's. Nothing moves
/// when the state or its reason changes: the labels keep a fixed height (a long reason is
/// elided, whole in its tooltip).
class WalkControls : public QWidget {
    Q_OBJECT
public:
    explicit WalkControls(QWidget* parent = nullptr);

    session::LoopState state() const { return state_; }
    /// Stand, Walk, Stop, Resume, then the emergency stop: triggering one is pressing its
    /// button (enabled alike).
    QList<QAction*> commandActions() const { return actions_; }
    /// The reason as the panel states it now (whole; the label may elide it).
    QString reasonShown() const;

public slots:
    void setState(zmp::session::LoopState state, const QString& reason);
    /// The link's phase (BalanceLoop::connectionChanged): a hold during which the link was down
    /// (a loss put the robot on hold) says, once the link is up again, that it is, rather than
    /// keep the loss as the reason as if it were now.
    void showConnection(const zmp::link::ConnectionState& connection);

signals:
    void connectRequested();
    void disconnectRequested();
    void standRequested();
    void walkRequested(int steps);
    void stopRequested();
    void emergencyStopRequested();
    void resumeRequested();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    QPushButton* button(const QString& text, const char* name, const char* icon);
    /// The action that presses `b`, with `keys` shown in its tooltip.
    QAction* actionFor(QPushButton* b, const QString& text, const QKeySequence& keys,
                       const char* name);
    void updateEnabled();
    void showReason();

    session::LoopState state_ = session::LoopState::Disconnected;
    QString reason_;
    bool linkUp_ = false;
    bool linkDownInState_ = false; ///< the link was down at some time in this state
    QList<QAction*> actions_;
    QLabel* stateLabel_ = nullptr;
    QLabel* reasonLabel_ = nullptr;
    QSpinBox* steps_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* disconnect_ = nullptr;
    QPushButton* stand_ = nullptr;
    QPushButton* walk_ = nullptr;
    QPushButton* stop_ = nullptr;
    QPushButton* emergency_ = nullptr;
    QPushButton* resume_ = nullptr;
};

} // namespace zmp::widgets
