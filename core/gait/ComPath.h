#pragma once

#include "gait/Gait.h"
#include "gait/Quintic.h"

namespace zmp::gait {

/// The designed CoM path, "human-like" as the LIPM references are (docs/gait.md): the CoM passes
/// midway between the feet at the middle of every double support, moving at B/T0, and starts and
/// stops at rest over the feet. Each step's piece is a quintic in time from the CoM's state when
/// the step begins to the next step's (position, velocity, zero acceleration), so neither the
/// velocity nor the acceleration jumps and a step-boundary change of plan re-plans from where
/// the CoM is.
class ComPath {
public:
    /// Plans the piece of `step`, beginning at t, whose support foot stands at `supportX` and
    /// whose swing foot lands at `swingTo`; `next` is the plan of the step after it. Step 0
    /// starts at rest at `restX`.
    void plan(double t, const StepState& step, double supportX, double swingTo,
              const StepPlan& next, double restX);
    /// The CoM's x at t.
    double at(double t) const { return path_.at(t).x; }

private:
    Quintic path_;
};

} // namespace zmp::gait
