#pragma once

#include <QColor>
#include <QString>

#include <vector>

class QPalette;

namespace zmp::widgets {

/// The colours of the console's plots in one palette: a canvas of their own and what is drawn
/// on it. Every curve, marker and label is at least 3:1 against the canvas (WCAG 2's contrast
/// for graphics and large text; tst_plot_colours measures it); the grid is meant to be faint.
struct PlotColours {
    QColor canvas;
    QColor grid;
    /// LivePlots' curves, per plot top to bottom (X_ZMP, θ lateral, θ torso, θ ankle), in its
    /// channels' order: the measured signal first, then its reference or design.
    std::vector<std::vector<QColor>> curves;
    QColor footEdge;   ///< the foot's toe and heel lines, ±X_S
    QColor footLabel;  ///< their labels
    QColor stepNumber; ///< each step's number, over the support shading
    QColor runBreak;   ///< the line where a new run began (a reconnect)
    QColor legendText;
    QColor legendBackground; ///< translucent: the curves behind stay faintly visible
    QColor legendBorder;
    QColor cursorText; ///< the tracker's readout and the zoom's rubber band
    QColor cursorBackground;
};

/// The console's light and dark palettes, or the desktop's. Qt 6.4 (Debian 12) has no
/// QStyleHints::colorScheme: "follow the desktop" then keeps the palette the platform gave the
/// application at start and calls it dark when its window colour is dark; from Qt 6.5 the
/// desktop's own colour scheme decides. Light and Dark are this console's own palettes.
class ColorScheme {
public:
    enum class Choice { FollowDesktop, Light, Dark };

    /// "desktop", "light", "dark" (what the settings store).
    static QString name(Choice choice);
    /// The choice named `name`; FollowDesktop for anything else.
    static Choice fromName(const QString& name);

    /// Makes `choice` the application's palette (the first call keeps the desktop's palette to
    /// return to).
    static void apply(Choice choice);
    /// Whether the desktop's scheme is dark.
    static bool desktopIsDark();

    static QPalette light();
    static QPalette dark();

    /// Whether `palette` is a dark one (its base, where text and plots are drawn, is dark).
    static bool isDark(const QPalette& palette);
    /// The plots' colours for `palette`: the dark set on a dark palette, the light one else.
    static PlotColours plotColours(const QPalette& palette);
};

} // namespace zmp::widgets
