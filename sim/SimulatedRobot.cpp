#include "sim/SimulatedRobot.h"

#include "sim/MjcfWriter.h"

#include <algorithm>
#include <cmath>

namespace zmp::sim {

namespace {

/// The values of MuJoCo's array `source` at `indices`.
template <std::size_t N>
std::array<double, N> gather(const mjtNum* source, const std::array<int, N>& indices) {
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
        out[i] = source[indices[i]];
    }
    return out;
}

} // namespace

std::string describe(FallCause cause) {
    switch (cause) {
    case FallCause::None:
        return "standing";
    case FallCause::TorsoTilted:
        return "the torso tilted beyond its limit";
    case FallCause::LinkOnGround:
        return "a link other than the feet touched the ground";
    case FallCause::PhysicsDiverged:
        return "the physics diverged";
    }
    return "unknown";
}

SimulatedRobotConfig SimulatedRobotConfig::ideal() {
    SimulatedRobotConfig c;
    c.servo.commandDelayS = 0;
    c.servo.deadbandRad = 0;
    c.servo.resolutionRad = 0;
    c.sensors.noiseN = 0;
    c.sensors.vibrationNPerRadS = 0;
    c.sensors.offsetSpreadCounts = 0;
    c.sensors.extraNoiseN = 0;
    return c;
}

SimulatedRobot::SimulatedRobot(const robot::RobotDescription& robot,
                               const SimulatedRobotConfig& config)
    : robot_(robot)
    , config_(config)
    , mjcf_(writeMjcf(robot, config.model))
    , model_(loadMjcf(mjcf_))
    , data_(mj_makeData(model_.get()))
    , servo_(robot, config.servo, config.model)
    , sensors_(robot, config.sensors, config.seed) {
    if (!data_) {
        throw SimError("MuJoCo could not allocate the simulation's data");
    }
    const mjModel& m = *model_;
    homeKey_ = objectId(m, mjOBJ_KEY, mjcf::kHomeKey);
    torsoBody_ = objectId(m, mjOBJ_BODY, std::string(robot::name(robot::LinkId::Torso)));
    rootPitchQpos_ = m.jnt_qposadr[objectId(m, mjOBJ_JOINT, mjcf::kRootPitch)];
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        const std::string name(robot::name(static_cast<robot::JointId>(j)));
        const int joint = objectId(m, mjOBJ_JOINT, name);
        qposAdr_[j] = m.jnt_qposadr[joint];
        dofAdr_[j] = m.jnt_dofadr[joint];
        actuator_[j] = objectId(m, mjOBJ_ACTUATOR, name);
    }
    for (std::size_t i = 0; i < robot::kSensorCount; ++i) {
        touchAdr_[i] = m.sensor_adr[objectId(m, mjOBJ_SENSOR, std::string(robot::sensorName(i)))];
    }
    linkGeom_.assign(static_cast<std::size_t>(m.ngeom), false);
    for (int g = 0; g < m.ngeom; ++g) {
        linkGeom_[static_cast<std::size_t>(g)] = (m.geom_contype[g] & mjcf::kLinkType) != 0;
    }
    data_->time = 0;
    reset();
}

void SimulatedRobot::reset() {
    // The robot is stood up again; its board does not reboot, so its clock runs on.
    const double time = data_->time;
    mj_resetDataKeyframe(model_.get(), data_.get(), homeKey_);
    data_->time = time;
    servo_ = ServoModel(robot_, config_.servo, config_.model);
    const double extraNoise = sensors_.config().extraNoiseN;
    sensors_ = SensorModel(robot_, config_.sensors, config_.seed);
    sensors_.setExtraNoise(extraNoise);
    forces_.clear();
    pendingImpulseNs_ = 0;
    fallCause_ = FallCause::None;
    mj_forward(model_.get(), data_.get());
    divergedWarnings_ = data_->warning[mjWARN_BADQACC].number;
}

void SimulatedRobot::step() {
    mjModel* m = model_.get();
    mjData* d = data_.get();
    const JointVector ctrl = servo_.controls(d->time, jointPositions());
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
        d->ctrl[actuator_[j]] = ctrl[j];
    }
    double force = pendingImpulseNs_ / m->opt.timestep;
    pendingImpulseNs_ = 0;
    for (const ActiveForce& f : forces_) {
        force += f.forceN;
    }
    // xfrc_applied acts at the body's centre of mass, in world coordinates.
    d->xfrc_applied[6 * torsoBody_ + 0] = force;
    mj_step(m, d);
    std::erase_if(forces_, [d](const ActiveForce& f) { return f.untilS <= d->time + 1e-9; });
    checkFall();
}

void SimulatedRobot::advance(double seconds) {
    const long steps = std::lround(seconds / model_->opt.timestep);
    // Only the last step's touch sensors are read: the others skip MuJoCo's sensor stage.
    model_->opt.disableflags |= mjDSBL_SENSOR;
    for (long i = 0; i + 1 < steps; ++i) {
        step();
    }
    model_->opt.disableflags &= ~mjDSBL_SENSOR;
    if (steps > 0) {
        step();
    }
}

void SimulatedRobot::checkFall() {
    if (fallCause_ != FallCause::None) {
        return; // latched until reset(): a fallen robot does not get up by itself
    }
    const mjData& d = *data_;
    if (d.warning[mjWARN_BADQACC].number != divergedWarnings_) {
        fallCause_ = FallCause::PhysicsDiverged;
        return;
    }
    if (std::fabs(torsoPitchRad()) > config_.fall.torsoPitchLimitRad) {
        fallCause_ = FallCause::TorsoTilted;
        return;
    }
    for (int c = 0; c < d.ncon; ++c) {
        const mjContact& contact = d.contact[c];
        if (linkGeom_[static_cast<std::size_t>(contact.geom1)] ||
            linkGeom_[static_cast<std::size_t>(contact.geom2)]) {
            fallCause_ = FallCause::LinkOnGround;
            return;
        }
    }
}

std::bitset<robot::kJointCount> SimulatedRobot::setTargets(const JointVector& targetsRad) {
    return servo_.command(targetsRad, data_->time);
}

void SimulatedRobot::holdPosture() {
    servo_.hold(jointPositions());
}

RobotReading SimulatedRobot::read() {
    RobotReading r;
    r.timeS = data_->time;
    r.positionsRad = jointPositions();
    double speedSum = 0;
    for (const double v : jointVelocities()) {
        speedSum += std::fabs(v);
    }
    r.forces = sensors_.sample(padForces(), speedSum);
    r.fallen = fallen();
    return r;
}

JointVector SimulatedRobot::jointPositions() const {
    return gather(data_->qpos, qposAdr_);
}

JointVector SimulatedRobot::jointVelocities() const {
    return gather(data_->qvel, dofAdr_);
}

JointVector SimulatedRobot::servoTorques() const {
    return gather(data_->actuator_force, actuator_);
}

PadForces SimulatedRobot::padForces() const {
    return gather(data_->sensordata, touchAdr_);
}

Eigen::Vector3d SimulatedRobot::centreOfMass() const {
    const mjtNum* c = data_->subtree_com + 3 * torsoBody_;
    return {c[0], c[1], c[2]};
}

double SimulatedRobot::torsoPitchRad() const {
    return data_->qpos[rootPitchQpos_];
}

void SimulatedRobot::push(double impulseNs) {
    pendingImpulseNs_ += impulseNs;
}

void SimulatedRobot::pushFor(double forceN, double durationS) {
    forces_.push_back({forceN, data_->time + durationS});
}

void SimulatedRobot::setSlope(double slopeRad) {
    slopeRad_ = slopeRad;
    // The robot stays in the ground's frame; the slope turns gravity: downhill is backwards.
    const double g = robot_.gravityMS2;
    model_->opt.gravity[0] = -g * std::sin(slopeRad);
    model_->opt.gravity[1] = 0;
    model_->opt.gravity[2] = -g * std::cos(slopeRad);
}

void SimulatedRobot::setExtraSensorNoise(double sigmaN) {
    sensors_.setExtraNoise(sigmaN);
}

} // namespace zmp::sim
