#include "loop/LoopStateMachine.h"

namespace zmp::loop {

const char* toString(LoopState state) {
    switch (state) {
    case LoopState::Disconnected:
        return "disconnected";
    case LoopState::Connected:
        return "connected";
    case LoopState::Standing:
        return "standing";
    case LoopState::Walking:
        return "walking";
    case LoopState::Stopping:
        return "stopping";
    case LoopState::Holding:
        return "holding";
    }
    return "unknown";
}

std::optional<Transition> LoopStateMachine::go(LoopState to, std::string reason) {
    Transition t{state_, to, std::move(reason)};
    state_ = to;
    refusal_.clear();
    if (to != LoopState::Holding) {
        holdReason_.clear();
    }
    return t;
}

std::optional<Transition> LoopStateMachine::refuse(std::string why) {
    refusal_ = std::string("in state ") + toString(state_) + ": " + std::move(why);
    return std::nullopt;
}

std::optional<Transition> LoopStateMachine::hold(std::string reason) {
    if (state_ == LoopState::Disconnected) {
        return refuse("not connected");
    }
    if (state_ == LoopState::Holding) {
        holdReason_ += "; " + reason; // already holding: keep every reason, no new transition
        return refuse("already holding");
    }
    holdReason_ = reason;
    return go(LoopState::Holding, std::move(reason));
}

std::optional<Transition> LoopStateMachine::linkUp() {
    linkLost_ = false;
    if (state_ != LoopState::Disconnected) {
        return refuse("the link is already up");
    }
    fallen_ = false;
    return go(LoopState::Connected, "link up");
}

std::optional<Transition> LoopStateMachine::linkClosed(const std::string& reason) {
    if (state_ == LoopState::Disconnected) {
        return refuse("not connected");
    }
    linkLost_ = false;
    fallen_ = false;
    return go(LoopState::Disconnected, reason);
}

std::optional<Transition> LoopStateMachine::stand() {
    if (state_ != LoopState::Connected) {
        return refuse(state_ == LoopState::Holding ? "holding: resume instead"
                                                   : "not connected or already up");
    }
    return go(LoopState::Standing, "stand requested");
}

std::optional<Transition> LoopStateMachine::walk() {
    if (state_ != LoopState::Standing) {
        return refuse("the robot must be standing to walk");
    }
    return go(LoopState::Walking, "walk requested");
}

std::optional<Transition> LoopStateMachine::stop(const std::string& reason) {
    if (state_ != LoopState::Walking) {
        return refuse("not walking");
    }
    return go(LoopState::Stopping, reason);
}

std::optional<Transition> LoopStateMachine::stepFinished() {
    if (state_ != LoopState::Stopping) {
        return refuse("not stopping");
    }
    return go(LoopState::Standing, "last step finished");
}

std::optional<Transition> LoopStateMachine::emergencyStop() {
    return hold("emergency stop");
}

std::optional<Transition> LoopStateMachine::linkLost(const std::string& reason) {
    linkLost_ = true;
    return hold("link lost: " + reason);
}

std::optional<Transition> LoopStateMachine::fell() {
    fallen_ = true;
    return hold("the robot fell");
}

std::optional<Transition> LoopStateMachine::robotHeld(const std::string& reason) {
    return hold(reason);
}

std::optional<Transition> LoopStateMachine::consoleHold(const std::string& reason) {
    return hold("the console lets go: " + reason);
}

std::optional<Transition> LoopStateMachine::resume() {
    if (state_ != LoopState::Holding) {
        return refuse("not holding");
    }
    if (linkLost_) {
        return refuse("the link is still lost");
    }
    if (fallen_) {
        return refuse("the robot has fallen: set it up and reconnect");
    }
    return go(LoopState::Standing, "resumed by the operator");
}

} // namespace zmp::loop
