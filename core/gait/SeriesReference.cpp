#include "gait/SeriesReference.h"

#include <cmath>
#include <numbers>

namespace zmp::gait {

SeriesReference::SeriesReference(const ReferenceShape& shape, int terms)
    : terms_(terms)
    , rampSlope_(shape.stepLength / shape.stepTime)
    , rampOffset_(shape.shift - 0.5 * shape.stepLength) {
    const double amplitude = shape.stepLength - 2.0 * shape.halfRange;
    const double w0 = shape.stepTime * shape.omega; // T0 * omega_n
    harmonics_.reserve(static_cast<std::size_t>(terms / 2));
    for (int n = 2; n <= terms; n += 2) {
        const double npi = n * std::numbers::pi;
        const double x = npi / shape.dsp;
        const double sinc = std::sin(x) / x;
        const double zmp = amplitude * 2.0 / npi * sinc; // 1 + cos(n pi) = 2 for even n
        harmonics_.push_back({npi / shape.stepTime, zmp, zmp * w0 * w0 / (w0 * w0 + npi * npi)});
    }
}

ReferenceSample SeriesReference::at(double t) const {
    const double ramp = rampSlope_ * t + rampOffset_;
    double zmp = ramp;
    double com = ramp;
    for (const Term& term : harmonics_) {
        const double s = std::sin(term.frequency * t);
        zmp += term.zmp * s;
        com += term.com * s;
    }
    return {zmp, com};
}

} // namespace zmp::gait
