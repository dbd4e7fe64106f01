#pragma once
// Where the robot's root stands for a posture: planar forward kinematics of the sagittal chain
// (docs/robot-description.md's frames and signs), enough to put the model's feet on the ground.

#include "robot/RobotDescription.h"

#include <array>

namespace zmp::sim {

/// The three planar root joints of the torso (slide x, slide z, hinge about y), relative to the
/// torso's place in the zero posture.
struct RootPose {
    double xM = 0;
    double zM = 0;
    double pitchRad = 0;
};

/// Height of the torso's origin (the midpoint of the hip axes) in the zero posture, legs straight
/// and feet flat on the ground: ankle height + shank + thigh.
double zeroPostureTorsoHeightM(const robot::RobotDescription& robot);

/// The root pose that stands the robot in `posture` (joint angles indexed by JointId): the torso
/// pitched so that the left foot is flat (foot pitch = torso + hip + knee + ankle = 0), the lowest
/// pad touching the ground, and the midpoint of the two soles at x = 0.
RootPose standingRootPose(const robot::RobotDescription& robot,
                          const std::array<double, robot::kJointCount>& posture);

} // namespace zmp::sim
