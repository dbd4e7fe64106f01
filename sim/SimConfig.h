#pragma once
// The simulated robot's knobs (docs/simulator.md). The paper describes the robot, not its servos,
// sensors or materials: every default here is our estimate and says so. SI units throughout.

#include <cstdint>

namespace zmp::sim {

/// What the MJCF model adds to the robot description: the physics the description does not
/// give. Used by MjcfWriter, so the viewer's file and the simulated robot share them.
struct ModelOptions {
    /// Physics time step: 1 ms or 2 ms (docs/performance.md measures both).
    double timestepS = 0.001;
    /// Reflected rotor inertia of each servo (gear ratio² × rotor inertia; ~250² × 8e-8 kg·m²
    /// for a hobby servo of this size). It also keeps the stiff servo loop stable at 1–2 ms.
    double servoArmatureKgM2 = 0.005;
    /// The servo's proportional loop reaches its stall torque at this position error: the
    /// stiffness is kp = max_torque / saturationErrorRad (2.9° by default).
    double servoSaturationErrorRad = 0.05;
    /// The servo loop's derivative time: kv = kp · derivativeTimeS.
    double servoDerivativeTimeS = 0.02;
    /// Sliding friction between the pads and the ground (rubber pads on a bench).
    double padFriction = 1.0;
    /// The touch sensor's site is this much larger than its pad, so that it catches the pad's
    /// contact point wherever the pad touches (simulator-notes.md).
    double touchSiteScale = 1.25;
};

/// The servo model beyond the MJCF actuator (docs/simulator.md, "Servos").
struct ServoConfig {
    /// Time from a command's arrival to the servos moving (the servo board's own latency).
    double commandDelayS = 0.002;
    /// The servo does not react to position errors smaller than this.
    double deadbandRad = 0.0017; // 0.1°
    /// Targets are rounded to this resolution (the board's pulse-width step; 0 = exact).
    double resolutionRad = 0.0015; // about 1 µs of a 1000 µs / 90° servo pulse
};

/// The force-sensor model (docs/simulator.md, "Force sensors").
struct SensorConfig {
    /// White noise on each reading, standard deviation in newtons.
    double noiseN = 0.03;
    /// Vibration picked up in motion: extra noise of this many newtons per rad/s of the summed
    /// joint speeds (servo gears and impacts shake the sensors).
    double vibrationNPerRadS = 0.02;
    /// Each channel's offset drifts from its calibration by a value drawn once, uniformly in
    /// ± this many counts.
    double offsetSpreadCounts = 2.0;
    /// Added noise, the "extra sensor noise" disturbance (newtons, standard deviation).
    double extraNoiseN = 0.0;
};

/// When the simulated robot counts as fallen (the FALLEN status bit).
struct FallConfig {
    /// Torso pitch beyond which the robot has fallen, whatever touches the ground.
    double torsoPitchLimitRad = 0.7854; // 45°
};

struct SimulatedRobotConfig {
    ModelOptions model;
    ServoConfig servo;
    SensorConfig sensors;
    FallConfig fall;
    /// Seeds every random part (sensor noise and offsets): the same seed, the same run.
    std::uint64_t seed = 1;

    /// No noise, no offsets, no deadband, delay or quantisation: the physics alone.
    static SimulatedRobotConfig ideal();
};

} // namespace zmp::sim
