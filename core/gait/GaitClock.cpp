#include "gait/GaitClock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace zmp::gait {

std::string_view toString(Phase phase) {
    return phase == Phase::Double ? "double" : "single";
}

std::string_view toString(Side side) {
    return side == Side::Left ? "left" : "right";
}

GaitClock::GaitClock(double stepTime, double dsp, Side footZero)
    : stepTime_(stepTime)
    , doubleSupport_(2.0 * stepTime / dsp)
    , footZero_(footZero) {
    std::vector<ParameterProblem> problems;
    for (const auto& [range, value] :
         {std::pair{limits::stepTime, stepTime}, std::pair{limits::dsp, dsp}}) {
        if (auto problem = checkRange(range, value)) {
            problems.push_back(std::move(*problem));
        }
    }
    throwOnErrors(std::move(problems));
}

GaitClock::GaitClock(const ReferenceParameters& p, Side footZero)
    : GaitClock(p.stepTime, p.dsp, footZero) {}

double GaitClock::stepStart(long long k) const {
    return static_cast<double>(k) * stepTime_ - 0.5 * doubleSupport_;
}

Side GaitClock::side(long long footprint) const {
    const bool sameAsZero = footprint % 2 == 0;
    if (sameAsZero) {
        return footZero_;
    }
    return footZero_ == Side::Left ? Side::Right : Side::Left;
}

GaitInstant GaitClock::at(double t) const {
    const double steps = (t + 0.5 * doubleSupport_) / stepTime_;
    if (!std::isfinite(steps) || std::fabs(steps) > 1e12) {
        throw std::invalid_argument("gait time t = " + withUnit(t, "s") +
                                    " is not finite or too far from 0");
    }
    auto k = static_cast<long long>(std::floor(steps));
    double inStep = t - stepStart(k);
    // Rounding can put t a hair outside [start, start + T0): move it to the step it is in.
    if (inStep < 0.0) {
        --k;
        inStep = t - stepStart(k);
    } else if (inStep >= stepTime_) {
        ++k;
        inStep = std::max(0.0, t - stepStart(k));
    }
    GaitInstant g{};
    g.step = k;
    g.supportFoot = k;
    g.supportSide = side(k);
    g.timeInStep = inStep;
    if (inStep < doubleSupport_) {
        g.phase = Phase::Double;
        g.timeInPhase = inStep;
        g.phaseDuration = doubleSupport_;
    } else {
        g.phase = Phase::Single;
        g.timeInPhase = inStep - doubleSupport_;
        g.phaseDuration = stepTime_ - doubleSupport_;
    }
    return g;
}

} // namespace zmp::gait
