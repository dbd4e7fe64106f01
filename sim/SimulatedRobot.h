#pragma once
// The paper's robot in MuJoCo (docs/simulator.md): physics, servo model and sensor model behind
// SI inputs and outputs, with no protocol. One instance owns its model and data; there is no
// global state, so several can run side by side on as many threads. Not thread-safe itself: one
// thread drives it.

#include "sim/MujocoModel.h"
#include "sim/SensorModel.h"
#include "sim/ServoModel.h"
#include "sim/SimConfig.h"

#include "robot/RobotDescription.h"

#include <Eigen/Core>

#include <bitset>
#include <string>
#include <vector>

namespace zmp::sim {

enum class FallCause {
    None,
    TorsoTilted,    ///< the torso's pitch went beyond FallConfig::torsoPitchLimitRad
    LinkOnGround,   ///< something other than a foot's pads touched the ground
    PhysicsDiverged ///< MuJoCo found the state unusable and reset it
};
std::string describe(FallCause cause);

/// What the board reads at the end of a control period.
struct RobotReading {
    double timeS = 0;
    AdcCounts forces{};
    JointVector positionsRad{};
    bool fallen = false;
};

class SimulatedRobot {
public:
    explicit SimulatedRobot(const robot::RobotDescription& robot,
                            const SimulatedRobotConfig& config = {});
    SimulatedRobot(const SimulatedRobot&) = delete;
    SimulatedRobot& operator=(const SimulatedRobot&) = delete;

    /// Stands the robot up again: the home posture, servos on the home targets, noise re-seeded,
    /// pushes cleared, the fall forgotten. The clock runs on (the board does not reboot); the
    /// slope and the extra noise are kept. A new robot starts so, at time 0.
    void reset();

    /// One physics step.
    void step();
    /// As many physics steps as make `seconds` (rounded to whole steps).
    void advance(double seconds);

    double timeS() const { return data_->time; }
    double timestepS() const { return model_->opt.timestep; }

    // ---- the servos ----
    /// Targets in radians, JointId order; returns the joints whose target was clamped to a limit.
    std::bitset<robot::kJointCount> setTargets(const JointVector& targetsRad);
    /// Stop at once and hold the current posture.
    void holdPosture();
    const JointVector& servoTargets() const { return servo_.targets(); }

    // ---- readings ----
    /// Reads the sensors through the sensor model (advances its noise) and the servo positions.
    RobotReading read();
    JointVector jointPositions() const;
    JointVector jointVelocities() const;
    /// The torque each servo applies (the actuator's force, within ± max torque).
    JointVector servoTorques() const;
    /// The pads' true normal forces in newtons (the touch sensors), sensor order.
    PadForces padForces() const;
    /// The whole robot's centre of mass in the world (x forward, z up).
    Eigen::Vector3d centreOfMass() const;
    double torsoPitchRad() const;
    bool fallen() const { return fallCause_ != FallCause::None; }
    FallCause fallCause() const { return fallCause_; }

    // ---- disturbances ----
    /// An impulse (N·s, positive forward) at the torso's centre of mass, delivered in one step.
    void push(double impulseNs);
    /// A force (N, positive forward) at the torso's centre of mass for `durationS`.
    void pushFor(double forceN, double durationS);
    /// The ground's slope (rad; positive: rising ahead), as gravity tilted in the robot's plane.
    void setSlope(double slopeRad);
    double slopeRad() const { return slopeRad_; }
    /// Extra noise on the force sensors (standard deviation, N).
    void setExtraSensorNoise(double sigmaN);

    // ---- the model ----
    const robot::RobotDescription& description() const { return robot_; }
    const SimulatedRobotConfig& config() const { return config_; }
    const std::string& mjcf() const { return mjcf_; }
    const mjModel& model() const { return *model_; }
    const mjData& data() const { return *data_; }

private:
    struct ActiveForce {
        double forceN;
        double untilS;
    };

    void checkFall();

    robot::RobotDescription robot_;
    SimulatedRobotConfig config_;
    std::string mjcf_;
    ModelPtr model_;
    DataPtr data_;
    ServoModel servo_;
    SensorModel sensors_;

    int homeKey_ = -1;
    int torsoBody_ = -1;
    int rootPitchQpos_ = -1;
    std::array<int, robot::kJointCount> qposAdr_{};
    std::array<int, robot::kJointCount> dofAdr_{};
    std::array<int, robot::kJointCount> actuator_{};
    std::array<int, robot::kSensorCount> touchAdr_{};
    std::vector<bool> linkGeom_; ///< by geom id: a link's box, whose touching the ground is a fall
    int divergedWarnings_ = 0;

    std::vector<ActiveForce> forces_;
    double pendingImpulseNs_ = 0;
    double slopeRad_ = 0;
    FallCause fallCause_ = FallCause::None;
};

} // namespace zmp::sim
