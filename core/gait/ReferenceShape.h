#pragma once

#include "gait/ReferenceParameters.h"

namespace zmp::gait {

/// One sample of the references, in metres.
struct ReferenceSample {
    double zmp; ///< X_ZMP_ref
    double com; ///< X_CoM_ref
};

/// What every reference kind reduces to: eqs. 7-8 with an effective shift and amplitude. Before
/// the double support smoothing, the ZMP on footprint k runs linearly over one step time from
/// k*B + shift - halfRange (heel side) to k*B + shift + halfRange (toe side), and the series'
/// amplitude factor is B - 2*halfRange (docs/reference.md).
struct ReferenceShape {
    double stepLength; ///< B, m
    double stepTime;   ///< T0, s
    double omega;      ///< omega_n, rad/s
    double dsp;        ///< DSP
    double shift;      ///< m: B*alpha*H in eqs. 7-8
    double halfRange;  ///< m: b*H in eqs. 7-8
};

/// The shape of p's kind: fixed (H = 0), Kurt (alpha = 0, H = 1), shifted (H = 1), proposed
/// (H = p.h()). Precondition: p passed requireValid().
ReferenceShape shapeOf(const ReferenceParameters& p);

} // namespace zmp::gait
