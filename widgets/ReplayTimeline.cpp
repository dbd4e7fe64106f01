#include "widgets/ReplayTimeline.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace zmp::widgets {

namespace {

constexpr int kMargin = 6; // px each side: the ends stay clickable

QColor colourOf(session::TimelineMark::Kind kind) {
    using K = session::TimelineMark::Kind;
    switch (kind) {
    case K::Step:
        return {170, 170, 170};
    case K::Fall:
        return {220, 30, 30};
    case K::Hold:
        return {240, 140, 0};
    case K::State:
        return {60, 60, 60};
    case K::Parameter:
        return {30, 90, 220};
    case K::Marker:
        return {20, 160, 60};
    case K::Other:
        break;
    }
    return {130, 100, 160};
}

// Taller marks for what matters more: falls and holds over the steps.
int heightOf(session::TimelineMark::Kind kind, int full) {
    using K = session::TimelineMark::Kind;
    return kind == K::Step || kind == K::Other ? full / 2 : full;
}

} // namespace

ReplayTimeline::ReplayTimeline(QWidget* parent)
    : QWidget(parent) {
    setObjectName("replayTimeline");
    setMinimumHeight(28);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setCursor(Qt::PointingHandCursor);
    setToolTip(tr("Steps (grey), falls (red), holds (orange), state changes, parameter changes "
                  "(blue) and markers (green); click to seek"));
}

void ReplayTimeline::setTimeline(const session::SessionTimeline& timeline) {
    timeline_ = timeline;
    position_s_ = timeline_.start_s;
    update();
}

void ReplayTimeline::setPosition(double t_s) {
    if (t_s != position_s_) {
        position_s_ = t_s;
        update();
    }
}

double ReplayTimeline::timeAt(int x) const {
    const int width = std::max(1, this->width() - 2 * kMargin);
    const double u = std::clamp(static_cast<double>(x - kMargin) / width, 0.0, 1.0);
    return timeline_.start_s + u * (timeline_.end_s - timeline_.start_s);
}

int ReplayTimeline::xOf(double t_s) const {
    const double span = timeline_.end_s - timeline_.start_s;
    const double u = span > 0 ? std::clamp((t_s - timeline_.start_s) / span, 0.0, 1.0) : 0.0;
    return kMargin + static_cast<int>(std::lround(u * (width() - 2 * kMargin)));
}

void ReplayTimeline::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const int bar = height() - 4;
    p.setPen(palette().mid().color());
    p.drawRect(kMargin, 2, width() - 2 * kMargin, bar);
    for (const session::TimelineMark& m : timeline_.marks) {
        p.setPen(QPen(colourOf(m.kind), m.kind == session::TimelineMark::Kind::Step ? 1 : 2));
        const int x = xOf(m.t_s);
        const int h = heightOf(m.kind, bar);
        p.drawLine(x, 2 + bar - h, x, 2 + bar);
    }
    p.setPen(QPen(palette().text().color(), 2));
    const int x = xOf(position_s_);
    p.drawLine(x, 0, x, height());
}

void ReplayTimeline::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        emit seekRequested(timeAt(event->position().toPoint().x()));
    }
}

void ReplayTimeline::mouseMoveEvent(QMouseEvent* event) {
    if (event->buttons() & Qt::LeftButton) {
        emit seekRequested(timeAt(event->position().toPoint().x()));
    }
}

} // namespace zmp::widgets
