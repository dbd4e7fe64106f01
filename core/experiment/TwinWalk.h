#pragma once
// One recorded walk of an experiment on the twin, the simulated robot in lock-step, through
// loop::WalkRun, the one walk (docs/results.md).

#include "loop/GaitFile.h"
#include "loop/ParameterSet.h"
#include "loop/WalkResult.h"
#include "robot/RobotDescription.h"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

namespace zmp::control {
class SvrController;
}

namespace zmp::experiment {

class CancelToken;

struct TwinWalkSpec {
    explicit TwinWalkSpec(loop::ParameterSet walkParameters)
        : parameters(std::move(walkParameters)) {}

    const robot::RobotDescription* robot = nullptr;
    loop::ParameterSet parameters;
    loop::GaitFile gait; ///< no cycle: the designed gait
    std::shared_ptr<control::SvrController> svr;
    std::uint64_t seed = 1;
    int steps = 4;
    std::string recordPath; ///< the session file to write (must not exist)
    std::string experiment; ///< recorded in the session's metadata ("table2")
};

struct TwinWalk {
    loop::WalkResult result{0};
    bool recorded = false; ///< the session was written and closed
    std::string recordError;
};

/// Walks `spec` on the calling thread (it runs an event loop until the walk ends) and returns
/// how it went. `cancel` interrupts it as SIGINT interrupts zmpctl walk: the robot holds, the
/// recording closes, the outcome is Interrupted. Throws ExperimentIoError when the recording
/// exists already or cannot be opened.
TwinWalk walkOnTwin(const TwinWalkSpec& spec, CancelToken& cancel);

} // namespace zmp::experiment
