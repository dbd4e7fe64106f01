#pragma once
// What the console (and the simulator) know about the robot: docs/robot-description.md is the
// schema of the file these values come from. SI units throughout (m, kg, s, rad, N, N·m).
//
// Frames: x forward, y to the robot's left, z up. Every link's frame has its origin on the axis of
// the joint that attaches it to its parent (the torso's at the midpoint of the two hip axes) and,
// in the zero posture (legs straight, feet flat, torso and pendulum upright), is parallel to the
// world frame.

#include "robot/Topology.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>

namespace zmp::robot {

struct Link {
    double massKg = 0;
    /// Distance along the link between its two joints (torso: hip axes to the pendulum's pivot;
    /// pendulum: pivot to its top; thigh: hip to knee; shank: knee to ankle; foot: heel to toe).
    double lengthM = 0;
    /// The link's centre of mass in its own frame.
    Eigen::Vector3d comM = Eigen::Vector3d::Zero();
    /// Full extents of a box centred on the CoM, for a simulator's geometry and inertia.
    Eigen::Vector3d sizeM = Eigen::Vector3d::Zero();

    /// Principal moments of inertia (kg·m²) of a uniform box of `sizeM` and `massKg`.
    Eigen::Vector3d boxInertia() const;
};

struct JointLimits {
    double minRad = 0;
    double maxRad = 0;
};

struct Joint {
    JointLimits limits;
    double maxSpeedRadS = 0;
    double maxTorqueNm = 0;
    int servoChannel = 0;
    /// The standing posture.
    double homeRad = 0;
};

/// Geometry shared by both feet. The sole frame of a foot has its origin at the centre of the sole
/// on the ground, x along the foot; force-sensor positions are given in it.
struct Feet {
    double widthM = 0;
    double soleThicknessM = 0;
    /// Height of the ankle axis above the ground when the foot stands flat.
    double ankleHeightM = 0;
    /// x of the ankle axis relative to the sole's centre (positive: ankle ahead of the centre).
    double ankleXM = 0;
    /// Radius of the pads through which the sensors touch the ground.
    double padRadiusM = 0;
};

/// counts -> newtons: F = gain · (counts − offset).
struct SensorCalibration {
    double offsetCounts = 0;
    double gainNPerCount = 0;
};

struct ForceSensor {
    /// Position in its foot's sole frame (x forward, y left).
    Eigen::Vector2d positionM = Eigen::Vector2d::Zero();
    SensorCalibration calibration;
};

struct Sensing {
    int adcBits = 10;
    /// Below this force a foot is taken to be in the air (and both feet: the robot lifted).
    double contactThresholdN = 0;
    /// The Butterworth low-pass that removes the sensors' vibration noise (section V).
    int filterOrder = 2;
    double filterCutoffHz = 0;

    /// The largest reading the ADC gives, 2^bits − 1.
    std::uint32_t maxCounts() const { return (std::uint32_t{1} << adcBits) - 1; }
};

/// Unit values of the normalised plots (sections IV and VI).
struct Normalisation {
    double torsoRad = 0;
    double ankleRad = 0;
    double lateralRad = 0;
    /// X_S: x of the force sensors, the largest possible X_ZMP.
    double xZmpM = 0;
};

/// How a controller's correction is shared (section V): torso += torsoShare · u,
/// ankle += ankleShare · u / ankleDivisor.
struct ControlSplit {
    double torsoShare = 0;
    double ankleShare = 0;
    double ankleDivisor = 1;
};

struct RobotDescription {
    static constexpr int kSchemaVersion = 1;

    std::string name;
    double gravityMS2 = 9.81;
    /// Distance between the two hip axes along y.
    double hipSpacingM = 0;
    std::array<Link, kLinkCount> links{};
    std::array<Joint, kJointCount> joints{};
    Feet feet;
    std::array<ForceSensor, kSensorCount> sensors{};
    Sensing sensing;
    Normalisation normalisation;
    ControlSplit controlSplit;

    const Link& link(LinkId id) const { return links[index(id)]; }
    const Joint& joint(JointId id) const { return joints[index(id)]; }
    double totalMassKg() const;
    /// The joint angles of the standing posture, indexed by JointId.
    std::array<double, kJointCount> homePosture() const;
};

} // namespace zmp::robot
