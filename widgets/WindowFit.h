#pragma once

class QMainWindow;
class QScreen;

namespace zmp::widgets {

/// A main window with docks made to fit a screen with fresh settings (1280x720, 1366x768,
/// 1920x1080 alike): most of the screen's usable area, centred; the right column as wide as its
/// docks' content needs (nothing cut, no horizontal scroll bar) and at least 22 lines; the
/// docks stacked in it each at its content's height but the last, which takes the rest; the
/// bottom docks as tall as their content wants, as far as the central widget keeps its
/// minimum (the plots yield height to them). The separators stay free to move.
class WindowFit {
public:
    static void fitTo(QMainWindow& window, const QScreen& screen);
    /// The docks' sizes alone, in the window's present size.
    static void sizeDocks(QMainWindow& window);
};

} // namespace zmp::widgets
