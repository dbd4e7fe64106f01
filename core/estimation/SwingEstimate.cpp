#include "estimation/SwingEstimate.h"

#include "estimation/EstimationError.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace zmp::estimation {
namespace {

void requireSensorReach(double xs) {
    if (auto problem = gait::checkRange(kSensorReach, xs)) {
        throw gait::ParameterError({std::move(*problem)});
    }
}

} // namespace

SwingEstimate estimateSwing(std::span<const SwingSample> samples, double xs) {
    requireSensorReach(xs);
    if (samples.empty()) {
        throw EstimationError("no swing-phase ZMP samples to estimate alpha_e and H_e from");
    }
    std::map<long long, std::pair<double, double>> extremes; // step -> (min, max), normalised
    int beyond = 0;
    for (const SwingSample& s : samples) {
        if (!std::isfinite(s.xZmp)) {
            throw EstimationError("step " + std::to_string(s.step) +
                                  ": a ZMP sample is not a finite number");
        }
        const double x = s.xZmp / xs;
        if (std::fabs(x) > 1.0) {
            ++beyond;
        }
        auto [it, added] = extremes.try_emplace(s.step, x, x);
        if (!added) {
            it->second.first = std::min(it->second.first, x);
            it->second.second = std::max(it->second.second, x);
        }
    }
    double sumOfSums = 0.0;   // sum_i (max_i + min_i)
    double sumOfRanges = 0.0; // sum_i (max_i - min_i)
    for (const auto& [step, minMax] : extremes) {
        sumOfSums += minMax.second + minMax.first;
        sumOfRanges += minMax.second - minMax.first;
    }
    SwingEstimate e{};
    e.steps = static_cast<int>(extremes.size());
    e.hE = sumOfRanges / e.steps / 2.0; // eq. 10
    if (sumOfRanges > 0.0) {
        e.alphaE = sumOfSums / (2.0 * sumOfRanges); // eq. 9
    }
    e.beyondXs = beyond;
    return e;
}

AlphaH referenceEquivalent(const SwingEstimate& e, const gait::ReferenceParameters& p, double xs) {
    requireSensorReach(xs);
    if (!e.alphaE) {
        throw EstimationError("alpha_e is undefined (every swing range is zero)");
    }
    if (p.stepLength <= 0.0 || p.dsp <= 2.0) {
        throw EstimationError("the reference equivalent needs a step length B > 0 and DSP > 2");
    }
    // Single support of footprint k, foot frame: shift +- b H (1 - 2/DSP), shift = alpha B H.
    const double reach = p.halfFoot * (1.0 - 2.0 / p.dsp);
    return {2.0 * *e.alphaE * reach / p.stepLength, e.hE * xs / reach};
}

} // namespace zmp::estimation
