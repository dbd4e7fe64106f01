#pragma once
// What the servos do with their targets before MuJoCo's actuators act on them (docs/simulator.md,
// "Servos"): targets clamped to the joint's limits and rounded to the servo's resolution, taken
// up after the command delay; a set-point that moves towards the target no faster than the
// servo's top speed (so that a load helping the motion cannot run the joint away: the servo
// brakes it); and a deadband in which the servo does not push. The torque limit is the
// actuator's force range in the MJCF model (the stall torque); the joint's back-EMF damping there
// (stall torque / top speed) is the motor's own speed limit.

#include "sim/SimConfig.h"

#include "robot/RobotDescription.h"

#include <array>
#include <bitset>
#include <deque>

namespace zmp::sim {

using JointVector = std::array<double, robot::kJointCount>; ///< JointId order (= the wire's)

class ServoModel {
public:
    /// `model` gives the servo loop's gains (they are the MJCF actuator's too).
    ServoModel(const robot::RobotDescription& robot, const ServoConfig& config,
               const ModelOptions& model);

    /// New targets arriving at `nowS`: clamped to the limits, quantised, effective after the
    /// delay. Returns the joints whose target was beyond a limit (and was clamped).
    std::bitset<robot::kJointCount> command(const JointVector& targetsRad, double nowS);

    /// Stop at once: the servos hold `positionsRad`; pending commands are dropped.
    void hold(const JointVector& positionsRad);

    /// The actuators' controls at `nowS` for the joints at `positionsRad`: the set-point each
    /// position servo is given, with the deadband applied (ctrl = q + deadzone(set-point − q)).
    /// Called once per physics step, with `nowS` increasing.
    JointVector controls(double nowS, const JointVector& positionsRad);

    /// The targets in force (after the delay).
    const JointVector& targets() const { return targets_; }
    /// Where each servo's set-point is on its way to the target.
    const JointVector& setPoints() const { return setPoints_; }
    const ServoConfig& config() const { return config_; }

private:
    struct Pending {
        double dueS;
        JointVector targets;
    };

    std::array<robot::JointLimits, robot::kJointCount> limits_;
    JointVector maxSpeed_{};
    ServoConfig config_;
    double lead_;
    double derivativeTimeS_;
    JointVector targets_{};
    JointVector setPoints_{};
    double lastS_ = 0;
    bool started_ = false;
    std::deque<Pending> pending_;
};

} // namespace zmp::sim
