#include "estimation/AlphaFromCom.h"

#include "estimation/EstimationError.h"
#include "gait/Reference.h"

#include <cmath>

namespace zmp::estimation {
namespace {

gait::Reference kurtOf(const gait::ReferenceParameters& p) {
    gait::ReferenceParameters kurt = p;
    kurt.kind = gait::ReferenceKind::Kurt;
    if (kurt.stepLength <= 0.0) {
        throw EstimationError("alpha from the CoM (eq. 6) needs a step length B > 0");
    }
    return gait::Reference(kurt);
}

} // namespace

double alphaFromCom(double comAtZero, const gait::ReferenceParameters& p) {
    const TimedValue single{0.0, comAtZero};
    return alphaFromCom(std::span(&single, 1), p);
}

double alphaFromCom(std::span<const TimedValue> com, const gait::ReferenceParameters& p) {
    const gait::Reference kurt = kurtOf(p);
    if (com.empty()) {
        throw EstimationError("no CoM samples to estimate alpha from");
    }
    for (std::size_t i = 0; i < com.size(); ++i) {
        if (!std::isfinite(com[i].t) || !std::isfinite(com[i].x)) {
            throw EstimationError("CoM sample " + std::to_string(i) + " is not finite");
        }
        if (i > 0 && com[i].t <= com[i - 1].t) {
            throw EstimationError("CoM sample " + std::to_string(i) +
                                  ": times must increase strictly");
        }
    }
    const double t0 = p.stepTime;
    double sum = 0.0;
    int count = 0;
    std::size_t i = 0;
    for (auto k = static_cast<long long>(std::ceil(com.front().t / t0));
         static_cast<double>(k) * t0 <= com.back().t; ++k) {
        const double t = static_cast<double>(k) * t0;
        while (i + 1 < com.size() && com[i + 1].t <= t) {
            ++i;
        }
        double x = com[i].x;
        if (com[i].t < t) { // between samples i and i + 1
            const double f = (t - com[i].t) / (com[i + 1].t - com[i].t);
            x += f * (com[i + 1].x - com[i].x);
        }
        sum += (x - kurt.at(t).world.com) / p.stepLength; // eq. 6 at t = k*T0
        ++count;
    }
    if (count == 0) {
        throw EstimationError(
            "the CoM trajectory spans no t = k*T0 (k whole), where eq. 6 applies");
    }
    return sum / count;
}

} // namespace zmp::estimation
