#include "gait/ClosedFormReference.h"

#include <cmath>

namespace zmp::gait {

ClosedFormReference::ClosedFormReference(const ReferenceShape& shape)
    : clock_(shape.stepTime, shape.dsp)
    , stepLength_(shape.stepLength)
    , stepTime_(shape.stepTime)
    , doubleSupport_(clock_.doubleSupportTime())
    , omega_(shape.omega)
    , shift_(shape.shift)
    , trimmed_(shape.halfRange * (1.0 - doubleSupport_ / shape.stepTime))
    , doubleSlope_((shape.stepLength - 2.0 * trimmed_) / doubleSupport_)
    , singleSlope_(2.0 * shape.halfRange / shape.stepTime) {
    // The ZMP's slope rises by J/T_ds where double support begins (s = 0) and falls by as much
    // where it ends (s = T_ds); J = B - 2*halfRange is the sawtooth's jump (the series'
    // amplitude factor). Each corner of size c at s_c adds c/(2 omega) exp(-omega |t - t_c|) to
    // the CoM (the bounded Green's function of x'' = omega^2 (x - p)); summed over every step,
    // exp(-omega u) becomes (exp(-omega u) + exp(-omega (T0 - u))) / (1 - exp(-omega T0)).
    const double jump = shape.stepLength - 2.0 * shape.halfRange;
    const double oneMinusQ = -std::expm1(-omega_ * stepTime_);
    cornerGain_ = jump / (2.0 * omega_ * doubleSupport_ * oneMinusQ);
}

double ClosedFormReference::offsetFromCorners(double s) const {
    // s in [0, T0): time since the double support began; u: time since the second corner.
    const double u = s >= doubleSupport_ ? s - doubleSupport_ : s - doubleSupport_ + stepTime_;
    const double first = std::exp(-omega_ * s) + std::exp(-omega_ * (stepTime_ - s));
    const double second = std::exp(-omega_ * u) + std::exp(-omega_ * (stepTime_ - u));
    return cornerGain_ * (first - second);
}

ReferenceSample ClosedFormReference::at(const GaitInstant& g) const {
    const double s = g.timeInStep;
    const double foot = static_cast<double>(g.supportFoot) * stepLength_ + shift_;
    // Double support: from the toe side of footprint k-1 to the heel side of footprint k.
    // Single support: heel side to toe side of footprint k (the sawtooth of eq. 2).
    const double zmp = g.phase == Phase::Double ? foot - stepLength_ + trimmed_ + doubleSlope_ * s
                                                : foot - trimmed_ + singleSlope_ * g.timeInPhase;
    return {zmp, zmp + offsetFromCorners(s)};
}

} // namespace zmp::gait
