#pragma once
// zmp-robot-sim's command line (docs/simulator.md, "zmp-robot-sim"): what it serves, how fast,
// with which robot and models, and the disturbances of the run.

#include "sim/Disturbance.h"
#include "sim/SimServer.h"
#include "sim/Simulator.h"
#include "sim/TcpPort.h"

#include "robot/RobotDescription.h"

#include <QStringList>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace zmp::robotsim {

struct RobotSimOptions {
    robot::RobotDescription robot;
    std::filesystem::path robotFile; ///< --robot (empty: the paper's robot)
    sim::SimulatorConfig simulator;
    sim::ServerConfig server;
    std::vector<sim::Disturbance> disturbances;
    /// Serve on a TCP port (else on a pseudo-terminal).
    bool tcp = false;
    int tcpPort = 0;
    std::string bindAddress = "127.0.0.1";
    /// TCP: a newcomer replaces a console silent (no valid frame) this long.
    double idleClientS = sim::TcpPort::kIdleReplaceS;
    std::filesystem::path link;
    /// Only write the MJCF model to this file and exit.
    std::filesystem::path writeMjcf;
    int priority = 30; ///< SCHED_FIFO priority of the simulation (0: normal scheduling)
};

/// Parses the arguments (without the program's name). Throws cli::UsageError for a bad command
/// line or a refused description, cli::IoFailure for a description file it cannot read; returns
/// nullopt when --help was printed.
std::optional<RobotSimOptions> parseRobotSimOptions(const QStringList& arguments);

} // namespace zmp::robotsim
