#pragma once

#include <QString>

class QPalette;

namespace zmp::widgets {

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
};

} // namespace zmp::widgets
