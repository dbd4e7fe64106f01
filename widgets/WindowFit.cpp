#include "widgets/WindowFit.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QScreen>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>

#include <algorithm>

namespace zmp::widgets {

namespace {

/// The window's docks in `area`, docked and shown, in the order they were made.
QList<QDockWidget*> docksIn(QMainWindow& window, Qt::DockWidgetArea area) {
    QList<QDockWidget*> docks;
    for (QDockWidget* d : window.findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) {
        if (!d->isFloating() && !d->isHidden() && window.dockWidgetArea(d) == area)
            docks << d;
    }
    return docks;
}

/// The docks of `docks` that are not behind another's tab (one per place they take).
QList<QDockWidget*> placesOf(QMainWindow& window, const QList<QDockWidget*>& docks) {
    QList<QDockWidget*> places;
    for (QDockWidget* d : docks) {
        const auto tabbed = window.tabifiedDockWidgets(d);
        if (std::none_of(tabbed.begin(), tabbed.end(),
                         [&places](QDockWidget* t) { return places.contains(t); }))
            places << d;
    }
    return places;
}

} // namespace

void WindowFit::fitTo(QMainWindow& window, const QScreen& screen) {
    // The screen's usable area (without panels), less the frame a window manager adds.
    const QRect available = screen.availableGeometry();
    const QSize size = QSize(available.width() * 95 / 100, available.height() * 92 / 100)
                           .boundedTo(available.size());
    window.resize(size);
    window.move(available.center() - QPoint(size.width() / 2, size.height() / 2));
    sizeDocks(window);
}

void WindowFit::sizeDocks(QMainWindow& window) {
    const int line = window.fontMetrics().lineSpacing();
    const int separator = window.style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent);

    // The right column: its widest content whole (each dock's minimum covers its content).
    const QList<QDockWidget*> right = docksIn(window, Qt::RightDockWidgetArea);
    int width = 22 * line;
    for (QDockWidget* d : right)
        width = std::max(width, d->minimumSizeHint().width());
    if (!right.isEmpty())
        window.resizeDocks(right, QList<int>(right.size(), width), Qt::Horizontal);
    // Stacked in it: each at its content's height but the last, which takes the rest.
    const QList<QDockWidget*> stacked = placesOf(window, right);
    for (qsizetype i = 0; i + 1 < stacked.size(); ++i)
        window.resizeDocks({stacked[i]}, {stacked[i]->sizeHint().height()}, Qt::Vertical);

    // The bottom row: as tall as its tallest content wants, the tab bar included, as far as the
    // central widget keeps its minimum height.
    const QList<QDockWidget*> bottom = docksIn(window, Qt::BottomDockWidgetArea);
    if (bottom.isEmpty())
        return;
    int tabs = 0;
    for (const QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
        tabs = std::max(tabs, bar->sizeHint().height());
    // Not more than 45 % of the window: the plots are what the operator watches.
    int wanted = 0;
    for (QDockWidget* d : bottom)
        wanted = std::max(wanted, d->sizeHint().height() + tabs);
    wanted = std::min(wanted, window.height() * 45 / 100);
    int room = window.height() - 2 * separator;
    if (window.menuWidget())
        room -= window.menuWidget()->sizeHint().height();
    if (auto* status = window.findChild<QStatusBar*>(QString(), Qt::FindDirectChildrenOnly))
        room -= status->sizeHint().height();
    if (window.centralWidget())
        room -= window.centralWidget()->minimumSizeHint().height();
    const int height = std::max(std::min(wanted, room), 4 * line);
    window.resizeDocks(bottom, QList<int>(bottom.size(), height), Qt::Vertical);
}

} // namespace zmp::widgets
