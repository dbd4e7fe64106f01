#include "widgets/DockScroll.h"

#include <QFontMetrics>
#include <QScrollBar>

namespace zmp::widgets {

DockScroll::DockScroll(QWidget* content, QWidget* parent)
    : QScrollArea(parent) {
    setObjectName(content->objectName() + QStringLiteral("Scroll"));
    setWidget(content);
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
}

QSize DockScroll::minimumSizeHint() const {
    // A few lines of text: small enough for 1280x720 with every dock open.
    const int line = fontMetrics().lineSpacing();
    return {8 * line, 4 * line};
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
