#pragma once

#include <string>

namespace zmp::loop {

/// How one walk ended (issue 12): every path a walk can take ends in exactly one of these.
enum class WalkOutcome {
    Walked,        ///< every step asked for was walked (or, walking until stopped, it stopped)
    Fell,          ///< the robot reported a fall
    LinkLost,      ///< the link to the robot was lost
    RobotHeld,     ///< the robot engaged its hold by itself (its command watchdog)
    Stopped,       ///< the operator stopped or disconnected before the steps asked for
    EmergencyStop, ///< the operator's emergency stop
    TimedOut,      ///< the run's own time limit passed
    Interrupted,   ///< the program was asked to end (SIGINT, SIGTERM)
    NoRobot,       ///< no robot answered within the connect timeout
    Refused, ///< the robot and the console refused each other (version, counts, identity, key)
};

/// The stable machine name (the JSON summary's `ended`): walked, fell, link_lost, robot_held,
/// stopped, emergency_stop, timed_out, interrupted, no_robot, refused.
const char* machineName(WalkOutcome outcome);

/// The outcome in the operator's words, for the console's Walk panel and status bar ("walked",
/// "the robot fell", "emergency stop"...): what the window shows, never what scripts read
/// (machineName()). Lower case, to follow "Walk: ".
const char* operatorWords(WalkOutcome outcome);

/// "1 step", "4 steps": a count of steps in words (the Walk panel's progress and result).
std::string stepCount(int steps);

/// The exit status zmpctl walk and zmp-console --exit-after-walk give for it (docs/cli.md; never
/// renumber: scripts rely on them).
int exitCode(WalkOutcome outcome);

/// How a walk ended and why, in words (e.g. "the robot held by itself: ...").
struct WalkEnd {
    WalkOutcome outcome = WalkOutcome::TimedOut;
    std::string reason;
};

} // namespace zmp::loop
