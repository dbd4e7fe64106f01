#pragma once
// SIGINT and SIGTERM as a flag a run loop polls (zmp-robot-sim, zmp-avr-board: no event loop),
// the handlers installed without SA_RESTART so that a wait returns at once; SIGPIPE ignored (a
// console that goes away is the port's business, not a reason to die).

#include <atomic>

namespace zmp::cli {

/// Installs the handlers; the flag turns true when either signal arrives.
const std::atomic<bool>& stopOnTerminationSignals();

} // namespace zmp::cli
