#include "gait/RecordedGait.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace zmp::gait {

namespace {

using robot::JointId;
using robot::Side;

/// The largest amplitude scale tried (*our choice*): three times the recorded person's
/// excursions is already far outside any human-like walk.
constexpr double kMaxScale = 3.0;
/// Phases at which the scaled pattern is checked against the joints' limits.
constexpr int kLimitChecks = 200;
/// A leg's own phase where it stops bearing weight: a person's toe-off (the double support of
/// our steps ends well before it).
constexpr double kStanceEnd = 0.6;
/// How far (rad) a swinging foot may pitch, toe down, where its ankle stops at its limit.
constexpr double kMaxSwingPitch = 0.6;

std::string text(double v) {
    std::ostringstream out;
    out.precision(4);
    out << v;
    return out.str();
}

} // namespace

RecordedGait::RecordedGait(const robot::RobotDescription& description,
                           std::shared_ptr<const GaitCycle> cycle, WalkingGaitDesign design,
                           BodyMotion body)
    : Gait(description, design.lateralAmplitude)
    , description_(description)
    , kinematics_(description)
    , legs_(description)
    , cycle_(std::move(cycle))
    , body_(body)
    , halfFoot_(description.link(robot::LinkId::LeftFoot).lengthM / 2)
    , clearance_(design.clearance)
    // The designed gait's standing posture (knees bent to its walking height): both gaits start
    // from and return to the same stance, so switching gaits while standing moves nothing.
    , standing_(WalkingGait(description, design).standingPosture()) {
    if (!cycle_) {
        throw std::invalid_argument("RecordedGait: no gait cycle");
    }
}

std::string RecordedGait::describe() const {
    return "recorded gait from " + cycle_->source();
}

robot::JointAngles RecordedGait::pattern(double phase, double gain) const {
    const SagittalAngles recorded = cycle_->at(phase);
    const SagittalAngles& mean = cycle_->mean();
    robot::JointAngles q = standing_;
    for (Side side : {Side::Left, Side::Right}) {
        const robot::Leg leg = robot::leg(side);
        for (JointId j : {leg.hip, leg.knee}) {
            const std::size_t i = robot::index(j);
            q[i] = standing_[i] + gain * (recorded[i] - mean[i]);
        }
        // Flat sole under an upright torso: the foot's pitch hip + knee + ankle is zero.
        q[robot::index(leg.ankle)] = -(q[robot::index(leg.hip)] + q[robot::index(leg.knee)]);
    }
    return q;
}

std::array<Eigen::Vector2d, 2> RecordedGait::solesFromHip(double phase, double gain) const {
    robot::RobotPose pose;
    kinematics_.solveFromTorso(pattern(phase, gain), robot::PlanarPose{}, pose);
    return {pose.soles[0].positionM, pose.soles[1].positionM};
}

double RecordedGait::soleDistance(double phase, double gain) const {
    const auto soles = solesFromHip(phase, gain);
    return soles[robot::index(Side::Left)].x() - soles[robot::index(Side::Right)].x();
}

Eigen::Vector2d RecordedGait::otherFromSupport(double phase, double gain) const {
    const auto soles = solesFromHip(phase, gain);
    const Side support = state().support;
    return soles[robot::index(robot::other(support))] - soles[robot::index(support)];
}

std::optional<double> RecordedGait::findScale(double stepLength, std::string& why) const {
    if (const auto cached = scales_.find(stepLength); cached != scales_.end()) {
        return cached->second;
    }
    // The first scale, going up from 0, whose left sole is B ahead at phase 0: a coarse scan
    // for the crossing, then bisection to 1e-12.
    const auto excess = [&](double g) {
        return soleDistance(0.0, g) - stepLength;
    };
    constexpr int kScan = 60;
    double low = 0;
    double high = -1;
    double farthest = 0;
    for (int i = 1; i <= kScan; ++i) {
        const double g = kMaxScale * i / kScan;
        const double e = excess(g);
        farthest = std::max(farthest, e + stepLength);
        if (e >= 0) {
            high = g;
            break;
        }
        low = g;
    }
    if (high < 0) {
        why = "the gait from " + cycle_->source() + " cannot make a " + text(stepLength) +
              " m step: scaled up to " + text(kMaxScale) + " times it reaches " + text(farthest) +
              " m at phase 0 (is phase 0 the left heel strike, the left foot ahead?)";
        return std::nullopt;
    }
    while (high - low > 1e-12) {
        const double mid = 0.5 * (low + high);
        (excess(mid) >= 0 ? high : low) = mid;
    }
    const double scale = high;
    for (int i = 0; i < kLimitChecks; ++i) {
        const double phase = static_cast<double>(i) / kLimitChecks;
        const robot::JointAngles q = pattern(phase, scale);
        for (Side side : {Side::Left, Side::Right}) {
            const robot::Leg leg = robot::leg(side);
            // A leg's own phase from its heel strike; while it bears weight (up to the end of
            // the double support after the other foot's heel strike, *our bound*: 0.6, a
            // person's toe-off) its sole must be flat; swinging, the ankle may stop at its limit
            // with the toe down, by at most kMaxSwingPitch.
            const double own = std::fmod(phase - (side == Side::Left ? 0.0 : 0.5) + 1.0, 1.0);
            for (JointId j : {leg.hip, leg.knee, leg.ankle}) {
                const auto& limits = description_.joint(j).limits;
                const double v = q[robot::index(j)];
                const double beyond = std::max(limits.minRad - v, v - limits.maxRad);
                const bool swingAnkle = j == leg.ankle && own >= kStanceEnd;
                if (beyond > (swingAnkle ? kMaxSwingPitch : 0.0)) {
                    why = "the gait from " + cycle_->source() + ", scaled by " + text(scale) +
                          " for a " + text(stepLength) + " m step, takes " +
                          std::string(robot::name(j)) + " to " + text(v) + " rad at phase " +
                          text(phase) + ", beyond its limits [" + text(limits.minRad) + ", " +
                          text(limits.maxRad) + "] rad";
                    return std::nullopt;
                }
            }
        }
    }
    scales_.emplace(stepLength, scale);
    return scale;
}

double RecordedGait::scaleFor(double stepLength) const {
    std::string why;
    const auto scale = findScale(stepLength, why);
    if (!scale) {
        throw std::invalid_argument(why);
    }
    return *scale;
}

void RecordedGait::checkPlan(const StepPlan& plan) const {
    scaleFor(plan.stepLength);
}

double RecordedGait::phaseAt(double timeInStep) const {
    const StepState& s = state();
    return 0.5 * static_cast<double>(s.step % 2) + 0.5 * timeInStep / s.plan.stepTime();
}

double RecordedGait::gainAt(double timeInStep) const {
    const StepPlan& p = state().plan;
    const double u = (timeInStep - p.doubleSupportTime) / p.singleSupportTime;
    return gainFrom_ + (gainTo_ - gainFrom_) * smootherstep(u);
}

double RecordedGait::beginStep(double t) {
    const StepState& s = state();
    gainFrom_ = s.step == 0 ? 0.0 : gainTo_;
    if (s.closing) {
        gainTo_ = 0.0;
    } else {
        // Plans are checked before they are taken (checkPlan); should one fail anyway, the walk
        // goes on at the scale it has rather than stopping mid-step.
        std::string why;
        gainTo_ = findScale(s.plan.stepLength, why).value_or(gainFrom_);
    }
    liftOff_ = otherFromSupport(phaseAt(s.plan.doubleSupportTime), gainFrom_);
    // The hip's height over the other sole (on the ground) minus its height over the support's.
    hipOffset_ = s.step == 0 ? 0.0 : -otherFromSupport(phaseAt(0.0), gainFrom_).y();
    landing_ = otherFromSupport(phaseAt(s.plan.stepTime()), gainTo_);
    const double supportX = footprints()[robot::index(s.support)];
    com_.plan(t, s, supportX, supportX + landing_.x(), nextPlan(), lastComX());
    return supportX + landing_.x();
}

GaitTargets RecordedGait::legTargets(double t) {
    const StepState& s = state();
    const Side support = s.support;
    const Side other = robot::other(support);
    const double phase = phaseAt(s.timeInStep);
    const double gain = s.doubleSupport ? gainFrom_ : gainAt(s.timeInStep);
    const auto fromHip = solesFromHip(phase, gain);
    const Eigen::Vector2d& supportFromHip = fromHip[robot::index(support)];
    const Eigen::Vector2d& otherFromHip = fromHip[robot::index(other)];

    GaitTargets targets;
    targets.soleX = footprints();
    std::array<Eigen::Vector2d, 2> soles;
    soles[robot::index(support)] = {footprints()[robot::index(support)], 0.0};
    soles[robot::index(other)] = {footprints()[robot::index(other)], 0.0};
    // The hip's height: the support leg's pattern, from where the other leg's put it when the
    // step began, the difference fading over the whole step (over the double support alone,
    // the hip would drop or rise by up to a centimetre in a few tenths of a second).
    Eigen::Vector2d hip = soles[robot::index(support)] - supportFromHip;
    hip.y() += (1 - smootherstep(s.timeInStep / s.plan.stepTime())) * hipOffset_;
    if (!s.doubleSupport) {
        // The pattern's swing, corrected so that it leaves the old footprint and lands on the
        // ground exactly: the correction fades in (out) from lift-off to landing.
        const double u = (s.timeInStep - s.plan.doubleSupportTime) / s.plan.singleSupportTime;
        const double fade = smootherstep(u);
        const Eigen::Vector2d relative = otherFromHip - supportFromHip;
        const double fromX = footprints()[robot::index(other)] - soles[robot::index(support)].x();
        Eigen::Vector2d swing = soles[robot::index(support)] + relative;
        swing.x() += (1 - fade) * (fromX - liftOff_.x());
        swing.y() -= (1 - fade) * liftOff_.y() + fade * landing_.y();
        // No higher than the designed gait's clearance c, softly (c·tanh(h/c): the pattern's
        // lift where it is low, smooth): a person lifts the foot several centimetres after
        // toe-off (the knee folds by ~60°) to swing a short pendulum fast; the robot swings
        // several times slower and needs only the clearance. Followed, that lift folded the
        // robot's swinging knee to ~1.5 rad with the flat ankle at its limit (toe down 0.6 rad,
        // the foot raised further for the toe) and the 0.12 m / 2.9 s gait fell
        // (docs/gait.md). *Our choice*; the paper only says "scaled to our biped".
        if (clearance_ > 0) {
            swing.y() = clearance_ * std::tanh(swing.y() / clearance_);
        }
        // Never lower than the designed gait's swing (a cycloid up to `clearance`): a person's
        // toe clears the ground by a few centimetres, a few millimetres once scaled to the
        // robot's legs, too little for servos that lag their commands.
        const double floor = clearance_ * 0.5 * (1 - std::cos(2 * std::numbers::pi * u));
        swing.y() = std::max(swing.y(), floor);
        soles[robot::index(other)] = swing;
        targets.soleX[robot::index(other)] = swing.x();
    }
    // BodyMotion::DesignedCom: the hip's height is the pattern's, its x puts the CoM on the
    // designed path (the person's CoM motion is a dynamic walk's, which the robot, many times
    // slower, may not keep). BodyMotion::Pattern: the hip is where the support leg's pattern puts
    // it, its x as well: the pattern's own body motion (issue 15); the CoM goes where it goes.
    const bool followPattern = body_ == BodyMotion::Pattern;
    targets.comX = followPattern ? 0.0 : com_.at(t);
    double hipX = hip.x();
    targets.joints = homePosture(); // the lateral pendulum's angle is the base's
    const auto placeLegs = [&](std::optional<Side> mayPitch, double* pitch) {
        if (followPattern) {
            return legs_.place(hip, soles, targets.joints, mayPitch, pitch);
        }
        return legs_.placeForCom(targets.comX, hip.y(), hipX, soles, targets.joints, mayPitch,
                                 pitch);
    };
    if (s.doubleSupport) {
        targets.ikReached = placeLegs(std::nullopt, nullptr);
    } else {
        // A swinging sole that pitches (its ankle at a limit) is raised so that its toe or heel
        // stays above the ground.
        double pitch = 0;
        Eigen::Vector2d& swing = soles[robot::index(other)];
        for (int round = 0; round < 3; ++round) {
            targets.ikReached = placeLegs(other, &pitch);
            const double lowest = halfFoot_ * std::abs(std::sin(pitch));
            if (swing.y() >= lowest) {
                break;
            }
            swing.y() = lowest;
        }
        targets.swingHeight = swing.y();
    }
    if (followPattern) {
        // The CoM the posture has (eq. 1, torso upright), for whoever plots the gait's CoM.
        robot::RobotPose pose;
        kinematics_.solveFromTorso(targets.joints, robot::PlanarPose{{hipX, hip.y()}, 0.0}, pose);
        targets.comX = pose.comM.x();
    }
    return targets;
}

} // namespace zmp::gait
