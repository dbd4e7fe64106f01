#pragma once

#include "gait/ClosedFormReference.h"
#include "gait/GaitClock.h"
#include "gait/ReferenceParameters.h"
#include "gait/SeriesReference.h"

#include <variant>
#include <vector>

namespace zmp::gait {

/// The X_ZMP and X_CoM references for one parameter set, with the gait timing that goes with
/// them. Built once per parameter set; at() is cheap enough for every control period (closed
/// form: about four exp() a call). Immutable, so safe to share between threads.
class Reference {
public:
    struct Point {
        GaitInstant gait;
        ReferenceSample world; ///< world frame: footprint k is centred at x = k*B
        ReferenceSample foot;  ///< the support foot's frame: x minus its centre supportFoot*B
    };

    /// Throws ParameterError when p has errors; keeps p's warnings (warnings()).
    explicit Reference(const ReferenceParameters& p, Side footZero = Side::Left);

    /// The references and the gait at time t (s); throws std::invalid_argument if t is not finite.
    Point at(double t) const;

    const ReferenceParameters& parameters() const { return parameters_; }
    const GaitClock& clock() const { return clock_; }
    const std::vector<ParameterProblem>& warnings() const { return warnings_; }

private:
    ReferenceParameters parameters_;
    std::vector<ParameterProblem> warnings_;
    GaitClock clock_;
    std::variant<ClosedFormReference, SeriesReference> evaluator_;
};

} // namespace zmp::gait
