#include "sim/StandingPose.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zmp::sim {

namespace {

using robot::JointId;
using robot::LinkId;

/// A point of the sagittal plane (x forward, z up).
struct Planar {
    double x = 0;
    double z = 0;
};

/// Rotation about +y by `pitch`: a positive pitch tips a link's top (+z) forward (+x).
Planar rotated(Planar v, double pitch) {
    const double c = std::cos(pitch);
    const double s = std::sin(pitch);
    return {v.x * c + v.z * s, -v.x * s + v.z * c};
}

Planar plus(Planar a, Planar b) {
    return {a.x + b.x, a.z + b.z};
}

struct FootPlacement {
    Planar soleCentre;     ///< relative to the torso's origin
    double lowestPadZ = 0; ///< the lowest point of its pads, relative to the torso's origin
};

FootPlacement placeFoot(const robot::RobotDescription& robot,
                        const std::array<double, robot::kJointCount>& q, robot::Side side,
                        double torsoPitch) {
    const robot::Leg leg = robot::leg(side);
    const double thighPitch = torsoPitch + q[robot::index(leg.hip)];
    const double shankPitch = thighPitch + q[robot::index(leg.knee)];
    const double footPitch = shankPitch + q[robot::index(leg.ankle)];
    const Planar knee = rotated({0, -robot.link(leg.thigh).lengthM}, thighPitch);
    const Planar ankle = plus(knee, rotated({0, -robot.link(leg.shank).lengthM}, shankPitch));
    const robot::Feet& feet = robot.feet;
    FootPlacement placement;
    placement.soleCentre = plus(ankle, rotated({-feet.ankleXM, -feet.ankleHeightM}, footPitch));
    placement.lowestPadZ = std::numeric_limits<double>::infinity();
    const std::size_t first = robot::index(side) * robot::kSensorsPerFoot;
    for (std::size_t i = first; i < first + robot::kSensorsPerFoot; ++i) {
        const Planar padCentre = plus(ankle, rotated({robot.sensors[i].positionM.x() - feet.ankleXM,
                                                      -feet.ankleHeightM + feet.padRadiusM},
                                                     footPitch));
        placement.lowestPadZ = std::min(placement.lowestPadZ, padCentre.z - feet.padRadiusM);
    }
    return placement;
}

} // namespace

double zeroPostureTorsoHeightM(const robot::RobotDescription& robot) {
    return robot.feet.ankleHeightM + robot.link(LinkId::LeftShank).lengthM +
           robot.link(LinkId::LeftThigh).lengthM;
}

RootPose standingRootPose(const robot::RobotDescription& robot,
                          const std::array<double, robot::kJointCount>& posture) {
    const double torsoPitch =
        -(posture[robot::index(JointId::LeftHip)] + posture[robot::index(JointId::LeftKnee)] +
          posture[robot::index(JointId::LeftAnkle)]);
    const FootPlacement left = placeFoot(robot, posture, robot::Side::Left, torsoPitch);
    const FootPlacement right = placeFoot(robot, posture, robot::Side::Right, torsoPitch);
    RootPose pose;
    pose.pitchRad = torsoPitch;
    pose.xM = -(left.soleCentre.x + right.soleCentre.x) / 2;
    // The torso's origin sits at zeroPostureTorsoHeightM() when the root joints are zero.
    pose.zM = -zeroPostureTorsoHeightM(robot) - std::min(left.lowestPadZ, right.lowestPadZ);
    return pose;
}

} // namespace zmp::sim
