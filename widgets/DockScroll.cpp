#include "widgets/DockScroll.h"

#include <QFontMetrics>
#include <QScrollBar>

#include <algorithm>

namespace zmp::widgets {

DockScroll::DockScroll(QWidget* content, QWidget* parent)
    : QScrollArea(parent) {
    setObjectName(content->objectName() + QStringLiteral("Scroll"));
    setWidget(content);
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
}

QSize DockScroll::minimumSizeHint() const {
    // A few lines of text high: small enough for 1280x720 with every dock open (the rest
    // scrolls); as wide as the content needs at least, so that nothing of it is cut at the
    // right or hidden behind a horizontal scroll bar.
    const int line = fontMetrics().lineSpacing();
    const int content = widget() ? widget()->minimumSizeHint().width() +
                                       verticalScrollBar()->sizeHint().width() + 2 * frameWidth()
                                 : 0;
    return {std::max(8 * line, content), 4 * line};
}

QSize DockScroll::sizeHint() const {
    if (!widget()) {
        return QScrollArea::sizeHint();
    }
    const QSize content = widget()->sizeHint();
    const int bar = verticalScrollBar()->sizeHint().width();
    return {content.width() + bar + 2 * frameWidth(), content.height() + 2 * frameWidth()};
}

} // namespace zmp::widgets
