#pragma once

#include "gait/ReferenceShape.h"

#include <vector>

namespace zmp::gait {

/// The references as the paper prints them (eqs. 2, 4-5, 7-8): ramp plus Fourier series, cut
/// after `terms` terms. The odd terms vanish (1 + cos n*pi = 0) and are skipped. It rings near
/// the double support corners (Gibbs); ClosedFormReference is its exact limit.
class SeriesReference {
public:
    /// Precondition: the shape comes from valid parameters and terms >= 1.
    SeriesReference(const ReferenceShape& shape, int terms);

    /// World frame at time t (s).
    ReferenceSample at(double t) const;

    int terms() const { return terms_; }

private:
    struct Term {
        double frequency; ///< rad/s: n*pi/T0
        double zmp;       ///< m: (B - 2bH) (1 + cos n*pi)/(n*pi) sinc(n*pi/DSP)
        double com;       ///< m: the same times T0^2 w^2 / (T0^2 w^2 + n^2 pi^2)
    };

    int terms_;
    double rampSlope_;  ///< B/T0
    double rampOffset_; ///< B*alpha*H - B/2
    std::vector<Term> harmonics_;
};

} // namespace zmp::gait
