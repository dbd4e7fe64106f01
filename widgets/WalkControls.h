#pragma once

#include "session/LoopSample.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QSpinBox;

namespace zmp::widgets {

/// The operator's commands to the balance loop, enabled only where the loop's state allows
/// them, and the state with its reason. The emergency stop is always within reach (Esc).
class WalkControls : public QWidget {
    Q_OBJECT
public:
    explicit WalkControls(QWidget* parent = nullptr);

    session::LoopState state() const { return state_; }

public slots:
    void setState(zmp::session::LoopState state, const QString& reason);

signals:
    void connectRequested();
    void disconnectRequested();
    void standRequested();
    void walkRequested(int steps);
    void stopRequested();
    void emergencyStopRequested();
    void resumeRequested();

private:
    QPushButton* button(const QString& text, const char* name);
    void updateEnabled();

    session::LoopState state_ = session::LoopState::Disconnected;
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
