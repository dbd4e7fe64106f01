#pragma once

#include "gait/GaitClock.h"
#include "gait/ReferenceShape.h"

namespace zmp::gait {

/// The exact value of the series of eqs. 2, 4-5 and 7-8 (docs/reference.md derives it): the
/// ZMP is piecewise linear (the heel-to-toe sawtooth plus ramp averaged over the double support
/// window), the CoM is the LIPM's periodic solution for that ZMP, the ZMP plus one decaying
/// exponential pair per corner of the ZMP. About four exp() per sample.
class ClosedFormReference {
public:
    /// Precondition: the shape comes from valid parameters (shapeOf after requireValid).
    explicit ClosedFormReference(const ReferenceShape& shape);

    /// World frame at time t (s).
    ReferenceSample at(double t) const { return at(clock_.at(t)); }
    /// World frame at an instant of clock().
    ReferenceSample at(const GaitInstant& g) const;

    const GaitClock& clock() const { return clock_; }

private:
    double offsetFromCorners(double s) const;

    GaitClock clock_;
    double stepLength_;
    double stepTime_;
    double doubleSupport_; ///< T_ds = 2*T0/DSP, the moving average's window
    double omega_;
    double shift_;
    double trimmed_;     ///< halfRange*(1 - T_ds/T0): the ZMP's reach at single support's ends
    double doubleSlope_; ///< m/s, dp/dt during double support
    double singleSlope_; ///< m/s, dp/dt during single support
    double cornerGain_;  ///< m, scales the corners' exponentials in the CoM
};

} // namespace zmp::gait
