#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace zmp::session {
class ReplayPlayer;
}

namespace zmp::widgets {

class ReplayTimeline;

/// The replay's controls (issue 14) over a session::ReplayPlayer: play/pause, one control
/// period back or forward, the speed (0.1x to 100x), the position and the session's length,
/// and the timeline with its steps and events, which seeks where it is clicked.
class ReplayBar : public QWidget {
    Q_OBJECT
public:
    ReplayBar(session::ReplayPlayer& player, QWidget* parent = nullptr);

    ReplayTimeline* timeline() const { return timeline_; }

private:
    void showPosition(double t_s);
    void showPlaying(bool playing);

    session::ReplayPlayer& player_;
    ReplayTimeline* timeline_ = nullptr;
    QPushButton* play_ = nullptr;
    QPushButton* back_ = nullptr;
    QPushButton* forward_ = nullptr;
    QComboBox* speed_ = nullptr;
    QLabel* position_ = nullptr;
};

} // namespace zmp::widgets
