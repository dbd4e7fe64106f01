#include "robot/Kinematics.h"

#include <cmath>

namespace zmp::robot {

namespace {

Eigen::Vector2d sagittal(const Eigen::Vector3d& v) {
    return {v.x(), v.z()};
}

} // namespace

Kinematics::Kinematics(const RobotDescription& description)
    : d_(description)
    , totalMassKg_(description.totalMassKg()) {}

double Kinematics::torsoPitch(const JointAngles& q, Side support) {
    // A joint's angle is its child's pitch minus its parent's; up from a flat foot (pitch 0):
    // shank = −ankle, thigh = shank − knee, torso = thigh − hip.
    const Leg l = leg(support);
    return -(q[index(l.hip)] + q[index(l.knee)] + q[index(l.ankle)]);
}

void Kinematics::solveFromTorso(const JointAngles& q, const PlanarPose& torso,
                                RobotPose& pose) const {
    pose.links[index(LinkId::Torso)] = torso;
    pose.torsoPitchRad = torso.pitchRad;
    const PitchRotation torsoRotation(torso.pitchRad);
    const auto inTorso = [&](const Eigen::Vector2d& v) {
        return Eigen::Vector2d(torso.positionM + torsoRotation(v));
    };

    // The pendulum turns about x: its point (x, y, z) goes to (x, y cos θ − z sin θ,
    // y sin θ + z cos θ), whose sagittal part is (x, y sin θ + z cos θ).
    const Link& pendulum = d_.link(LinkId::Pendulum);
    const double lateral = q[index(JointId::Lateral)];
    PlanarPose& pivot = pose.links[index(LinkId::Pendulum)];
    const Eigen::Vector2d pivotInTorso(0.0, d_.link(LinkId::Torso).lengthM);
    pivot.positionM = inTorso(pivotInTorso);
    pivot.pitchRad = torso.pitchRad;
    const Eigen::Vector2d pendulumCom(pendulum.comM.x(), pendulum.comM.y() * std::sin(lateral) +
                                                             pendulum.comM.z() * std::cos(lateral));
    pose.linkComM[index(LinkId::Pendulum)] = inTorso(pivotInTorso + pendulumCom);
    pose.linkComM[index(LinkId::Torso)] = inTorso(sagittal(d_.link(LinkId::Torso).comM));

    for (const Side side : {Side::Left, Side::Right}) {
        const Leg l = leg(side);
        PlanarPose& thigh = pose.links[index(l.thigh)];
        thigh.positionM = torso.positionM; // both hip axes project onto the torso's origin
        thigh.pitchRad = torso.pitchRad + q[index(l.hip)];
        const PitchRotation thighRotation(thigh.pitchRad);
        PlanarPose& shank = pose.links[index(l.shank)];
        shank.positionM = thigh.positionM + thighRotation({0.0, -d_.link(l.thigh).lengthM});
        shank.pitchRad = thigh.pitchRad + q[index(l.knee)];
        const PitchRotation shankRotation(shank.pitchRad);
        PlanarPose& foot = pose.links[index(l.foot)];
        foot.positionM = shank.positionM + shankRotation({0.0, -d_.link(l.shank).lengthM});
        foot.pitchRad = shank.pitchRad + q[index(l.ankle)];
        const PitchRotation footRotation(foot.pitchRad);

        pose.linkComM[index(l.thigh)] =
            thigh.positionM + thighRotation(sagittal(d_.link(l.thigh).comM));
        pose.linkComM[index(l.shank)] =
            shank.positionM + shankRotation(sagittal(d_.link(l.shank).comM));
        pose.linkComM[index(l.foot)] =
            foot.positionM + footRotation(sagittal(d_.link(l.foot).comM));
        PlanarPose& sole = pose.soles[index(side)];
        sole.positionM = foot.positionM + footRotation({-d_.feet.ankleXM, -d_.feet.ankleHeightM});
        sole.pitchRad = foot.pitchRad;
    }

    // Eq. 1: X_CoM = Σ m_i x_i / Σ m_i (and the same for z).
    Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < kLinkCount; ++i) {
        weighted += d_.links[i].massKg * pose.linkComM[i];
    }
    pose.comM = weighted / totalMassKg_;
}

void Kinematics::solve(const JointAngles& q, Side support, RobotPose& pose) const {
    // Solve from the torso at the origin, then move everything so that the support sole is the
    // origin; its pitch is 0 by construction of the torso's pitch.
    solveFromTorso(q, {Eigen::Vector2d::Zero(), torsoPitch(q, support)}, pose);
    const Eigen::Vector2d shift = -pose.soles[index(support)].positionM;
    for (auto& link : pose.links) {
        link.positionM += shift;
    }
    for (auto& com : pose.linkComM) {
        com += shift;
    }
    for (auto& sole : pose.soles) {
        sole.positionM += shift;
    }
    pose.comM += shift;
}

RobotPose Kinematics::solve(const JointAngles& q, Side support) const {
    RobotPose pose;
    solve(q, support, pose);
    return pose;
}

double standingNaturalFrequency(const RobotDescription& description) {
    const RobotPose pose = Kinematics(description).solve(description.homePosture(), Side::Left);
    return std::sqrt(description.gravityMS2 / pose.comM.y());
}

} // namespace zmp::robot
