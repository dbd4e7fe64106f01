#pragma once

namespace zmp::app {

/// While it lives (around the QApplication's construction), a platform plugin that cannot open
/// a display ends the program with a message saying so and the exit code NoDisplay, instead of
/// Qt's abort (exit 134 and a core): `zmp-console` started over ssh without X forwarding, or
/// with DISPLAY naming no server. The window is not there yet, so no robot is connected.
class DisplayGuard {
public:
    DisplayGuard();
    ~DisplayGuard();
    DisplayGuard(const DisplayGuard&) = delete;
    DisplayGuard& operator=(const DisplayGuard&) = delete;
};

} // namespace zmp::app
