#pragma once
// What every experiment is run with, from zmpctl's options or the console's dialog.

#include "loop/GaitFile.h"
#include "robot/RobotDescription.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace zmp::control {
class SvrController;
}

namespace zmp::experiment {

struct ExperimentSetup {
    std::string name;                    ///< "table1", "table2", "sweep"
    std::vector<std::uint64_t> seeds{1}; ///< the simulator's seeds: each configuration once each
    int steps = 4;                       ///< steps a walk (the paper's 4)
    robot::RobotDescription robot;
    loop::GaitFile gait;                         ///< no cycle: the designed gait
    std::shared_ptr<control::SvrController> svr; ///< for the walks with the SVR
    std::string folder;                          ///< the sessions' folder; empty: a temporary one
    int workers = 1; ///< walks at once (each on its own threads); results do not depend on it
};

} // namespace zmp::experiment
