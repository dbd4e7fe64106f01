#pragma once

#include "gait/ReferenceParameters.h"

#include <string_view>

namespace zmp::gait {

enum class Phase { Double, Single };
enum class Side { Left, Right };

/// "double" or "single".
std::string_view toString(Phase phase);
/// "left" or "right".
std::string_view toString(Side side);

/// Where a time falls in the gait (docs/reference.md, "Gait timing").
struct GaitInstant {
    long long step;        ///< k: from k*T0 - T_ds/2 to (k+1)*T0 - T_ds/2
    Phase phase;           ///< double support first (centred on t = k*T0), then single support
    long long supportFoot; ///< footprint k, centred at x = k*B, supports step k
    Side supportSide;      ///< which physical foot footprint k is
    double timeInStep;     ///< s since step k began, in [0, T0)
    double timeInPhase;    ///< s since the phase began
    double phaseDuration;  ///< s: T_ds = 2*T0/DSP for double support, T0 - T_ds for single
};

/// The gait's timing, consistent with the references: step k's double support (the ZMP's
/// transfer from footprint k-1 to footprint k) lasts T_ds = 2*T0/DSP and is centred on
/// t = k*T0; its single support on footprint k follows. Footprint 0 is `footZero` (the left
/// foot by default) and the feet alternate. Cheap: one floor and a few comparisons.
class GaitClock {
public:
    /// Throws ParameterError when T0 or DSP is out of range (limits::stepTime, limits::dsp).
    GaitClock(double stepTime, double dsp, Side footZero = Side::Left);
    explicit GaitClock(const ReferenceParameters& p, Side footZero = Side::Left);

    /// The instant t (s). Throws std::invalid_argument for a non-finite t or one more than
    /// 1e12 steps away from 0.
    GaitInstant at(double t) const;

    double stepTime() const { return stepTime_; }
    double doubleSupportTime() const { return doubleSupport_; }
    double singleSupportTime() const { return stepTime_ - doubleSupport_; }
    /// The time (s) step k begins: k*T0 - T_ds/2.
    double stepStart(long long k) const;
    /// The physical foot of footprint k.
    Side side(long long footprint) const;

private:
    double stepTime_;
    double doubleSupport_;
    Side footZero_;
};

} // namespace zmp::gait
