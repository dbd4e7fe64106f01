#pragma once

#include "session/SessionTimeline.h"

#include <QWidget>

namespace zmp::widgets {

/// A recorded session's time line (issue 14): its steps and events marked at their times
/// (steps grey, falls red, holds orange, state changes dark, parameter changes blue, the
/// operator's markers green), the replay's position as a black line; a click or a drag seeks.
class ReplayTimeline : public QWidget {
    Q_OBJECT
public:
    explicit ReplayTimeline(QWidget* parent = nullptr);

    void setTimeline(const session::SessionTimeline& timeline);
    double position_s() const { return position_s_; }
    /// The session time at x (widget coordinates), within the session's span.
    double timeAt(int x) const;
    /// The x of a session time.
    int xOf(double t_s) const;

    QSize sizeHint() const override { return {600, 36}; }

public slots:
    void setPosition(double t_s);

signals:
    void seekRequested(double t_s);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    session::SessionTimeline timeline_;
    double position_s_ = 0;
};

} // namespace zmp::widgets
