#pragma once
// The console's window on the real built-in simulator (lock-step), offscreen, for the GUI tests
// of app/console (they link zmp_console_app): its options and the widgets a test reads.

#include "ConsoleOptions.h"

#include "widgets/ConnectionPanel.h"
#include "widgets/LinkStatusPanel.h"

#include <QLabel>
#include <QPushButton>
#include <QWidget>

namespace zmp::test {

/// The built-in simulator in lock-step, not connected at start.
inline app::ConsoleOptions simulated(bool record = false) {
    app::ConsoleOptions o;
    o.target.kind = app::ConnectionTarget::Kind::Simulator;
    o.target.realTime = false;
    o.connectAtStart = false;
    o.record = record;
    return o;
}

inline QPushButton* button(QWidget& w, const char* name) {
    return w.findChild<QPushButton*>(QString::fromLatin1(name));
}

inline widgets::ConnectionPanel& connectionPanel(QWidget& w) {
    auto* p = w.findChild<widgets::ConnectionPanel*>(QStringLiteral("connectionPanel"));
    if (!p)
        qFatal("no connection panel");
    return *p;
}

inline widgets::LinkStatusPanel& linkPanel(QWidget& w) {
    return *w.findChild<widgets::LinkStatusPanel*>(QStringLiteral("linkStatusPanel"));
}

/// The loop's state as WalkControls shows it.
inline QString stateText(QWidget& w) {
    return w.findChild<QLabel*>(QStringLiteral("stateLabel"))->text();
}

} // namespace zmp::test
