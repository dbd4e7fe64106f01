#include "sim/Simulator.h"

namespace zmp::sim {

Simulator::Simulator(const robot::RobotDescription& robot, const SimulatorConfig& config,
                     RobotEndpoint::Output output)
    : robot_(std::make_unique<SimulatedRobot>(robot, config.robot))
    , endpoint_(*robot_, config.endpoint, std::move(output)) {}

void Simulator::runPeriod() {
    schedule_.applyDue(robot_->timeS(), *robot_, endpoint_);
    endpoint_.runPeriod();
}

void Simulator::resetRobot() {
    robot_->reset();
}

} // namespace zmp::sim
