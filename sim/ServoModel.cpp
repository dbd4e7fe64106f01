#include "sim/ServoModel.h"

#include <algorithm>
#include <cmath>

namespace zmp::sim {

ServoModel::ServoModel(const robot::RobotDescription& robot, const ServoConfig& config,
                       const ModelOptions& model)
    : config_(config)
    , lead_(model.servoSaturationErrorRad)
    , derivativeTimeS_(model.servoDerivativeTimeS)
    , targets_(robot.homePosture())
    , setPoints_(targets_) {
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        limits_[j] = robot.joints[j].limits;
        maxSpeed_[j] = robot.joints[j].maxSpeedRadS;
    }
}

std::bitset<robot::kJointCount> ServoModel::command(const JointVector& targetsRad, double nowS) {
    std::bitset<robot::kJointCount> clamped;
    Pending p{nowS + config_.commandDelayS, {}};
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        double t = targetsRad[j];
        if (t < limits_[j].minRad || t > limits_[j].maxRad) {
            clamped.set(j);
            t = std::clamp(t, limits_[j].minRad, limits_[j].maxRad);
        }
        if (config_.resolutionRad > 0) {
            t = std::round(t / config_.resolutionRad) * config_.resolutionRad;
            // Rounding must not carry a target past the limit it was clamped to.
            t = std::clamp(t, limits_[j].minRad, limits_[j].maxRad);
        }
        p.targets[j] = t;
    }
    pending_.push_back(p);
    return clamped;
}

void ServoModel::hold(const JointVector& positionsRad) {
    pending_.clear();
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        targets_[j] = std::clamp(positionsRad[j], limits_[j].minRad, limits_[j].maxRad);
    }
    setPoints_ = targets_;
}

JointVector ServoModel::controls(double nowS, const JointVector& positionsRad) {
    // The physics clock adds up time steps: allow for its rounding.
    while (!pending_.empty() && pending_.front().dueS <= nowS + 1e-9) {
        targets_ = pending_.front().targets;
        pending_.pop_front();
    }
    const double dt = started_ ? nowS - lastS_ : 0.0;
    started_ = true;
    lastS_ = nowS;
    JointVector ctrl{};
    const double band = config_.deadbandRad;
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        // The set-point runs towards the target at the servo's top speed, and no further ahead
        // of the joint than the error that saturates the servo: a joint held back does not see
        // its set-point run away, to catch it up later at more than top speed. (A joint that
        // runs ahead is not followed: the servo brakes it.)
        const double q = positionsRad[j];
        const double before = setPoints_[j];
        const double reach = maxSpeed_[j] * dt;
        double step = std::clamp(targets_[j] - before, -reach, reach);
        if (step > 0) {
            step = std::min(step, std::max(0.0, q + lead_ - before));
        } else {
            step = std::max(step, std::min(0.0, q - lead_ - before));
        }
        const double s = before + step;
        setPoints_[j] = s;
        const double error = s - q;
        // Inside the band the servo does not push; outside it pushes as if the band were not
        // there minus its width, so the torque has no jump at the band's edge.
        const double effective = error - std::clamp(error, -band, band);
        // The actuator is kp (ctrl − q) − kv q̇; the servo's derivative term acts on the
        // velocity error (ṡ − q̇), hence ctrl = q + e + (kv / kp) ṡ.
        const double setPointSpeed = dt > 0 ? (s - before) / dt : 0.0;
        ctrl[j] = q + effective + derivativeTimeS_ * setPointSpeed;
    }
    return ctrl;
}

} // namespace zmp::sim
