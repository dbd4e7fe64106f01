#pragma once

namespace zmp::app {

/// The application's identity and look, set once before the window opens (main, and the GUI
/// tests that need the same settings): organisation and application names (where QSettings
/// keeps the console's settings), version, window icon, and the colour scheme the operator
/// chose last (View ▸ Colours). The display name is deliberately not set: the platform would
/// append it to every title ("ZMP Console 0.1.0 — simulated robot — ZMP Console").
void setUpApplication();

} // namespace zmp::app
