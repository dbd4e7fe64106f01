#pragma once
// The simulated robot as the console meets it in-process (`zmp-console --simulate`,
// `zmpctl walk --simulate`, the tests): a SimulatedRobot, the RobotEndpoint on top, and the
// scripted disturbances, behind a byte-level face: bytes in with write(), bytes out through the
// Output callback, one control period per runPeriod(). Lock-step is the caller's choice: call
// runPeriod() when the command answering the last frame has been written (awaitingAnswer()
// turns false), or on a timer for real time. No global state; one thread drives an instance.

#include "sim/Disturbance.h"
#include "sim/RobotEndpoint.h"
#include "sim/SimulatedRobot.h"

#include "robot/RobotDescription.h"

#include <memory>
#include <span>

namespace zmp::sim {

struct SimulatorConfig {
    SimulatedRobotConfig robot;
    EndpointConfig endpoint;
};

class Simulator {
public:
    Simulator(const robot::RobotDescription& robot, const SimulatorConfig& config,
              RobotEndpoint::Output output = {});

    /// Console to robot.
    void write(std::span<const std::uint8_t> bytes) { endpoint_.receive(bytes); }
    /// One control period: due disturbances, physics, the robot's frames out.
    void runPeriod();
    /// Stands the robot up again in its home posture (after a fall); the clock runs on. The
    /// protocol's state is kept: a hold stays until the console releases it.
    void resetRobot();

    void schedule(const Disturbance& d) { schedule_.add(d); }
    /// Applies a disturbance now.
    void disturb(const Disturbance& d) { d.apply(*robot_, endpoint_); }

    SimulatedRobot& robot() { return *robot_; }
    const SimulatedRobot& robot() const { return *robot_; }
    RobotEndpoint& endpoint() { return endpoint_; }
    const RobotEndpoint& endpoint() const { return endpoint_; }
    bool awaitingAnswer() const { return endpoint_.awaitingAnswer(); }
    double timeS() const { return robot_->timeS(); }

private:
    std::unique_ptr<SimulatedRobot> robot_; ///< on the heap: the endpoint holds a reference
    RobotEndpoint endpoint_;
    DisturbanceSchedule schedule_;
};

} // namespace zmp::sim
