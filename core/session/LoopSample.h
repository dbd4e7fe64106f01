#pragma once

#include "robot/Topology.h" // the counts' one home (header only: no library dependency)

#include <array>
#include <cstdint>

namespace zmp::session {

/// 4 under each foot: l0..l3, r0..r3 (robot/Topology.h; the wire's count is asserted against it).
inline constexpr int kForceSensorCount = static_cast<int>(robot::kSensorCount);
/// Hip, knee, ankle left; the same right; the lateral pendulum (robot/Topology.h).
inline constexpr int kJointCount = static_cast<int>(robot::kJointCount);

/// The balance loop's states (core/loop's state machine); stored as their number.
enum class LoopState : std::uint8_t {
    Disconnected = 0,
    Connected = 1,
    Standing = 2,
    Walking = 3,
    Stopping = 4,
    Holding = 5,
};

enum class SupportPhase : std::uint8_t { Single = 0, Double = 1 };
enum class Foot : std::uint8_t { Left = 0, Right = 1 };

/// Everything one control period of the balance loop saw, computed and sent, in SI units
/// (m, s, rad, N). The loop produces one per sensor frame; the GUI plots them, the recorder
/// stores them, replay and the metrics read them back. A plain value: copied through rings.
struct LoopSample {
    std::uint64_t period = 0;           ///< the loop's period counter since it started
    std::uint32_t sensorSequence = 0;   ///< the sensor frame's sequence number
    std::uint32_t parameterVersion = 0; ///< the parameter set in force this period
    double robotTime_s = 0;             ///< the robot's own clock, from the sensor frame
    double gaitTime_s = 0;              ///< time since walking started (0 while standing)
    std::int64_t arrival_ns = 0;        ///< monotonic time the frame arrived at the console
    double latency_s = 0;               ///< arrival to command written

    LoopState state = LoopState::Disconnected;
    int step = 0; ///< the gait's step k
    SupportPhase phase = SupportPhase::Double;
    Foot supportFoot = Foot::Left;
    std::uint16_t robotStatus = 0; ///< the sensor frame's status bits

    /// What the pipeline took in, as received (a re-run feeds these back): the 8 force
    /// channels' raw ADC counts, and whether the frame carried servo positions (then
    /// jointMeasured_rad holds them as received; otherwise it holds the command).
    std::array<std::uint16_t, kForceSensorCount> forceCounts{};
    bool servoReported = false;

    std::array<double, kForceSensorCount> force_N{}; ///< calibrated and filtered
    double forceLeft_N = 0;
    double forceRight_N = 0;
    double xZmp_m = 0;       ///< measured X_ZMP (CoP), support foot's frame
    double xZmpRef_m = 0;    ///< the reference, support foot's frame
    double xComRef_m = 0;    ///< the CoM reference, support foot's frame
    double error_m = 0;      ///< e = X_ZMP - X_ZMP_ref
    double deltaError_m = 0; ///< e's change over the period
    /// x_com - x_com_ref: the CoM from the measured angles (eq. 1) minus the reference's, in the
    /// support foot's frame (the com controller's input, and the SVR's when trained on it)
    double comError_m = 0;
    double deltaComError_m = 0; ///< the CoM error's change over the period, low-passed (45 ms)

    double correction_rad = 0;      ///< the controller's output after its output stage
    double torsoCorrection_rad = 0; ///< share added at the hips
    double ankleCorrection_rad = 0; ///< share added at the ankles

    double thetaTorso_rad = 0;   ///< torso pitch (from the joint angles)
    double thetaAnkle_rad = 0;   ///< support ankle angle
    double thetaLateral_rad = 0; ///< lateral pendulum angle

    std::array<double, kJointCount> jointCommand_rad{};  ///< what was sent
    std::array<double, kJointCount> jointMeasured_rad{}; ///< what the servos reported
};

} // namespace zmp::session
