#include "loop/WalkOutcome.h"

namespace zmp::loop {

const char* machineName(WalkOutcome outcome) {
    switch (outcome) {
    case WalkOutcome::Walked:
        return "walked";
    case WalkOutcome::Fell:
        return "fell";
    case WalkOutcome::LinkLost:
        return "link_lost";
    case WalkOutcome::RobotHeld:
        return "robot_held";
    case WalkOutcome::Stopped:
        return "stopped";
    case WalkOutcome::EmergencyStop:
        return "emergency_stop";
    case WalkOutcome::TimedOut:
        return "timed_out";
    case WalkOutcome::Interrupted:
        return "interrupted";
    case WalkOutcome::NoRobot:
        return "no_robot";
    case WalkOutcome::Refused:
        return "refused";
    }
    return "unknown";
}

const char* operatorWords(WalkOutcome outcome) {
    switch (outcome) {
    case WalkOutcome::Walked:
        return "walked";
    case WalkOutcome::Fell:
        return "the robot fell";
    case WalkOutcome::LinkLost:
        return "link lost";
    case WalkOutcome::RobotHeld:
        return "the robot held by itself";
    case WalkOutcome::Stopped:
        return "stopped";
    case WalkOutcome::EmergencyStop:
        return "emergency stop";
    case WalkOutcome::TimedOut:
        return "timed out";
    case WalkOutcome::Interrupted:
        return "interrupted";
    case WalkOutcome::NoRobot:
        return "no robot answered";
    case WalkOutcome::Refused:
        return "refused";
    }
    return "ended for an unknown reason";
}

std::string stepCount(int steps) {
    return std::to_string(steps) + (steps == 1 ? " step" : " steps");
}

int exitCode(WalkOutcome outcome) {
    // 0, 3 and 4 as zmpctl gave them before the outcomes had their own codes (1 is an internal
    // failure, 2 a usage error, 5 a file error); 130 is what a shell reports for Ctrl-C.
    switch (outcome) {
    case WalkOutcome::Walked:
        return 0;
    case WalkOutcome::Fell:
        return 3;
    case WalkOutcome::LinkLost:
    case WalkOutcome::TimedOut:
    case WalkOutcome::NoRobot:
        return 4;
    case WalkOutcome::RobotHeld:
        return 6;
    case WalkOutcome::Stopped:
        return 7;
    case WalkOutcome::EmergencyStop:
        return 8;
    case WalkOutcome::Refused:
        return 9;
    case WalkOutcome::Interrupted:
        return 130;
    }
    return 1;
}

} // namespace zmp::loop
