#pragma once

#include "session/LoopSample.h"

#include <optional>
#include <string>

namespace zmp::loop {

using session::LoopState;

const char* toString(LoopState state);

/// A change of state with its reason: every transition becomes a session event.
struct Transition {
    LoopState from;
    LoopState to;
    std::string reason;
};

/// The balance loop's states and the only ways between them (issue 8):
///
///   disconnected --link up--> connected --stand--> standing --walk--> walking
///   walking --stop / last step begun--> stopping --step finished--> standing
///   connected, standing, walking, stopping --emergency stop / link lost / fell / the robot's
///       own hold / the console letting go--> holding
///   holding --resume (link up, not fallen)--> standing
///   any --link closed--> disconnected
///
/// Each request returns the transition it made, or nullopt with refusal() saying why not.
class LoopStateMachine {
public:
    LoopState state() const { return state_; }
    const std::string& refusal() const { return refusal_; }
    /// Why the loop is holding (empty when it is not).
    const std::string& holdReason() const { return holdReason_; }

    std::optional<Transition> linkUp();
    std::optional<Transition> linkClosed(const std::string& reason);
    std::optional<Transition> stand();
    std::optional<Transition> walk();
    std::optional<Transition> stop(const std::string& reason);
    std::optional<Transition> stepFinished();
    std::optional<Transition> emergencyStop();
    std::optional<Transition> linkLost(const std::string& reason);
    std::optional<Transition> fell();
    /// The robot holds by itself (e.g. its command watchdog): `reason` says what it reported.
    std::optional<Transition> robotHeld(const std::string& reason);
    /// The console lets go (interrupted, timed out) and holds the robot: `reason` says why.
    std::optional<Transition> consoleHold(const std::string& reason);
    std::optional<Transition> resume();

private:
    std::optional<Transition> go(LoopState to, std::string reason);
    std::optional<Transition> refuse(std::string why);
    std::optional<Transition> hold(std::string reason);

    LoopState state_ = LoopState::Disconnected;
    std::string refusal_;
    std::string holdReason_;
    bool linkLost_ = false;
    bool fallen_ = false;
};

} // namespace zmp::loop
