#include "gait/WalkingGait.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace zmp::gait {

namespace {

using robot::Side;

constexpr double kPi = std::numbers::pi;

} // namespace

WalkingGait::WalkingGait(const robot::RobotDescription& description, WalkingGaitDesign design)
    : Gait(description, design.lateralAmplitude)
    , legs_(description)
    , design_(design) {
    const auto& left = robot::leg(Side::Left);
    const double legLength =
        description.link(left.thigh).lengthM + description.link(left.shank).lengthM;
    hipHeight_ = description.feet.ankleHeightM + design_.legExtension * legLength;
    bool reached = false;
    standing_ = solvePosture(0.0, {0.0, 0.0}, Side::Right, 0.0, &reached);
    if (!reached) {
        throw std::invalid_argument("WalkingGait: the standing posture is out of the legs' reach");
    }
}

double WalkingGait::beginStep(double t) {
    const StepState& s = state();
    const double supportX = footprints()[robot::index(s.support)];
    const double swingTo = s.closing ? supportX : supportX + s.plan.stepLength;
    com_.plan(t, s, supportX, swingTo, nextPlan(), lastComX());
    return swingTo;
}

GaitTargets WalkingGait::legTargets(double t) {
    const StepState& s = state();
    GaitTargets targets;
    targets.soleX = footprints();
    const Side swing = robot::other(s.support);
    if (!s.doubleSupport) {
        // A cycloid: the foot leaves and lands with zero speed and zero height rate.
        const double u = (s.timeInStep - s.plan.doubleSupportTime) / s.plan.singleSupportTime;
        targets.soleX[robot::index(swing)] =
            swingFrom() + (swingTo() - swingFrom()) * (u - std::sin(2 * kPi * u) / (2 * kPi));
        targets.swingHeight = design_.clearance * 0.5 * (1 - std::cos(2 * kPi * u));
    }
    targets.comX = com_.at(t);
    targets.joints =
        solvePosture(targets.comX, targets.soleX, swing, targets.swingHeight, &targets.ikReached);
    return targets;
}

robot::JointAngles WalkingGait::solvePosture(double comX, const std::array<double, 2>& soleX,
                                             Side swing, double swingHeight, bool* reached) const {
    robot::JointAngles q = homePosture(); // the lateral pendulum's angle is set by the caller
    std::array<Eigen::Vector2d, 2> soles;
    for (Side side : {Side::Left, Side::Right}) {
        soles[robot::index(side)] = {soleX[robot::index(side)], side == swing ? swingHeight : 0.0};
    }
    double hipX = comX;
    *reached = legs_.placeForCom(comX, hipHeight_, hipX, soles, q);
    return q;
}

} // namespace zmp::gait
