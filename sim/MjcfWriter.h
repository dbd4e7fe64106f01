#pragma once
// The MJCF model of the robot, written from its description (docs/simulator.md, "The model"), so
// that the simulated robot is always the described one. The same text is what
// `zmp-robot-sim --write-mjcf FILE` writes for MuJoCo's own viewer.

#include "sim/SimConfig.h"

#include "robot/RobotDescription.h"

#include <string>

namespace zmp::sim {

/// The names the model gives to what the simulator looks up.
namespace mjcf {
inline constexpr const char* kRootX = "root_x";
inline constexpr const char* kRootZ = "root_z";
inline constexpr const char* kRootPitch = "root_pitch";
inline constexpr const char* kFloor = "floor";
inline constexpr const char* kHomeKey = "home";
/// Bodies, link geoms, joints and actuators carry the description's names ("left_knee").
/// Pads are geoms "pad_l0"..; their touch sites "touch_l0"..; the touch sensors "l0"..
std::string padGeom(std::size_t sensor);
std::string touchSite(std::size_t sensor);

/// Collision classes (MuJoCo's contype/conaffinity bits): the floor touches the pads and the
/// links' boxes; the pads and boxes touch nothing of the robot; the foot plates touch nothing,
/// so that the feet meet the ground only through their sensor pads, as on the real robot.
inline constexpr int kFloorType = 1;
inline constexpr int kPadType = 2;
inline constexpr int kLinkType = 4;
} // namespace mjcf

/// The MJCF text: torso with the three planar root joints, hips, knees and ankles as hinges about
/// y, the lateral pendulum as a hinge about x, one box geom per link from its size (its inertia
/// from the description), four pad spheres under each foot with a touch sensor on a slightly
/// larger site, one position servo per joint, and a "home" keyframe standing in the description's
/// home posture.
std::string writeMjcf(const robot::RobotDescription& robot, const ModelOptions& options);

} // namespace zmp::sim
