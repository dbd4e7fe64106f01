#pragma once

#include "loop/GaitFile.h"
#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"
#include "session/SessionMetadata.h"

#include <string>

namespace zmp::loop {

class WalkRun;

/// What a recording of walks says about itself, the same from zmpctl walk and the console (one
/// home for it, so that the session browser lists both alike: finding 15, the console's
/// recordings were listed Ended "unknown", Gait "–").
struct WalkRecording {

    /// The `ended` a recording writes when no walk was asked for (a console run that only
    /// connected or stood the robot).
    static constexpr const char* kNoWalk = "no_walk";

    /// The gait as a recording names it (metadata and summary `gait`): "designed", or the file's
    /// label (FILE (sha256 HEX)), "human: " before it when walked as the pattern's own motion.
    static std::string gaitName(const GaitFile& file);

    /// The metadata a recording opens with: robot_id, sensor_x_m (X_S, eq. 12), the parameters in
    /// force, the connection target, the gait.
    static session::SessionMetadata metadata(const robot::RobotDescription& robot,
                                             const ParameterSet& parameters,
                                             const std::string& target, const GaitFile& gait);

    /// How the recording ended, for its summary: the outcome of `last`, the last walk (machineName:
    /// walked, fell, ...), "interrupted" when it was still under way, kNoWalk without one.
    static std::string ending(const WalkRun* last);
};

} // namespace zmp::loop
