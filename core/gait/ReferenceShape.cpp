#include "gait/ReferenceShape.h"

namespace zmp::gait {

ReferenceShape shapeOf(const ReferenceParameters& p) {
    // Each kind is eqs. 7-8 with its own (alpha, H): eq. 2 is H = 1 and alpha = 0, eqs. 4-5 are
    // H = 1, and H = 0 holds the ZMP at the foot's centre (the fixed reference).
    double alpha = p.alpha;
    double h = 1.0;
    switch (p.kind) {
    case ReferenceKind::Fixed:
        alpha = 0.0;
        h = 0.0;
        break;
    case ReferenceKind::Kurt:
        alpha = 0.0;
        break;
    case ReferenceKind::Shifted:
        break;
    case ReferenceKind::Proposed:
        h = p.h();
        break;
    }
    return {p.stepLength, p.stepTime, p.omega, p.dsp, p.stepLength * alpha * h, p.halfFoot * h};
}

} // namespace zmp::gait
