#include "gait/ComPath.h"

namespace zmp::gait {

void ComPath::plan(double t, const StepState& step, double supportX, double swingTo,
                   const StepPlan& next, double restX) {
    const Quintic::State now = step.step == 0 ? Quintic::State{restX, 0.0, 0.0} : path_.at(t);
    const double end = t + step.plan.stepTime();
    if (step.closing) {
        // Come to rest over the feet, side by side, when the closing step ends.
        path_ = Quintic(t, now, end, {supportX, 0.0, 0.0});
        return;
    }
    // Next step: the CoM passes midway between the feet at the middle of its double support,
    // moving at B/T0 (what the LIPM references do at steady speed).
    const double speed = next.stepLength / next.stepTime();
    const double midway = 0.5 * (supportX + swingTo);
    const double atNextStart = midway - speed * next.doubleSupportTime / 2;
    path_ = Quintic(t, now, end, {atNextStart, speed, 0.0});
}

} // namespace zmp::gait
