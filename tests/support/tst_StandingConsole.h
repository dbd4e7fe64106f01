#pragma once
// A console window on the real built-in simulator (lock-step), offscreen, that a GUI test of
// app/console drives with its buttons to standing or walking (the tests link zmp_console_app).

#include "ConsoleSession.h"
#include "MainWindow.h"
#include "tst_ConsoleWindow.h"

#include "robot/DescriptionLoader.h"

#include <QSpinBox>
#include <QTest>

namespace zmp::test {

// Lock-step robot time runs at the machine's pace: generous limits, never a fixed sleep.
inline constexpr int kStepTimeout_ms = 60000;

/// A console window on the simulator, shown, connected and standing with the buttons.
struct StandingConsole {
    app::ConsoleSession session{robot::paperRobot(), simulated()};
    app::MainWindow window{session};

    /// Shows the window, connects and stands; false if it did not get there.
    bool stand() {
        window.show();
        if (!QTest::qWaitForWindowExposed(&window))
            return false;
        QTest::mouseClick(button(window, "connectButton"), Qt::LeftButton);
        if (!QTest::qWaitFor([&] { return button(window, "standButton")->isEnabled(); }, 10000))
            return false;
        QTest::mouseClick(button(window, "standButton"), Qt::LeftButton);
        return QTest::qWaitFor([&] { return button(window, "walkButton")->isEnabled(); }, 10000);
    }
    /// Sets the steps box and presses Walk.
    void walk(int steps) {
        window.findChild<QSpinBox*>(QStringLiteral("stepsBox"))->setValue(steps);
        QTest::mouseClick(button(window, "walkButton"), Qt::LeftButton);
    }
    /// stand(), then walk() a long walk and wait until the loop walks.
    bool walkingLong() {
        if (!stand())
            return false;
        walk(1000);
        return QTest::qWaitFor([&] { return stateText(window) == QStringLiteral("Walking"); },
                               kStepTimeout_ms);
    }
    /// The loop's own state (asks its thread).
    session::LoopState loopState() {
        auto state = session::LoopState::Disconnected;
        session.loopThread().invokeAndWait([&state](loop::BalanceLoop& l) { state = l.state(); });
        return state;
    }
};

} // namespace zmp::test
