#pragma once
// One recorded walk of an experiment on the built-in simulated robot (lock-step), through
// loop::WalkRun, the one walk (docs/results.md).

#include "loop/GaitFile.h"
#include "loop/ParameterSet.h"
#include "loop/WalkResult.h"
#include "robot/RobotDescription.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace zmp::control {
class SvrController;
}
namespace zmp::app {
class TerminationSignals;
}

namespace zmp::cli {

struct ExperimentWalkSpec {
    explicit ExperimentWalkSpec(loop::ParameterSet walkParameters)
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

struct ExperimentWalk {
    loop::WalkResult result{0};
    bool recorded = false; ///< the session was written and closed
    std::string recordError;
};

/// Walks `spec` and returns how it went. SIGINT/SIGTERM (`terminate`) interrupt it as they
/// interrupt zmpctl walk: the robot holds, the recording closes, the outcome is Interrupted.
/// Throws IoFailure when the recording cannot be opened.
ExperimentWalk runExperimentWalk(const ExperimentWalkSpec& spec,
                                 app::TerminationSignals& terminate);

} // namespace zmp::cli
