#pragma once

#include <QScrollArea>

namespace zmp::widgets {

/// A dock's content in a scroll area: the dock can be made as low as the screen needs (its
/// minimum is a few lines) and what does not fit scrolls, but never narrower than its content
/// needs: texts wrap in the width they get, nothing is cut at the right.
class DockScroll : public QScrollArea {
    Q_OBJECT
public:
    /// Takes `content` (reparented); the scroll area is named after it ("<name>Scroll").
    explicit DockScroll(QWidget* content, QWidget* parent = nullptr);

    QSize minimumSizeHint() const override;
    /// The content's own size, so that a dock opens as big as its content wants.
    QSize sizeHint() const override;
};

} // namespace zmp::widgets
