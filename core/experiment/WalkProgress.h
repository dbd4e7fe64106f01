#pragma once

#include "loop/WalkOutcome.h"

#include <cstdint>
#include <string>

namespace zmp::experiment {

/// One walk of an experiment has ended: what the progress line says.
struct WalkProgress {
    int done = 0;  ///< walks ended so far, this one included
    int total = 0; ///< walks the experiment makes in all
    std::string label;
    std::uint64_t seed = 1;
    loop::WalkOutcome outcome = loop::WalkOutcome::Walked;
    int stepsDone = 0;
    int steps = 0;
    double xnRms = 0;    ///< NaN when no step was measured
    double nmRmsDeg = 0; ///< NaN when no step was measured
    bool recorded = true;
};

/// "[3/18] table2-B0.07-Ts2-proposed-svr-seed1 seed 1: walked, 4 of 4 steps, XN_RMS 0.212,
/// NM_RMS 1.41 deg", locale-free: zmpctl's stderr line and the console's progress text.
std::string progressText(const WalkProgress& p);

} // namespace zmp::experiment
