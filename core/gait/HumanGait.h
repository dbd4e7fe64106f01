#pragma once

#include "gait/RecordedGait.h"

#include <filesystem>
#include <memory>
#include <string>

namespace zmp::gait {

/// The paper's robot's gait (issue 15; section IV "using the trajectories of the human gait",
/// refs. [9], [33]): a human sagittal cycle of hip, knee and ankle angles scaled to the robot as
/// gait::RecordedGait scales it, with the body moving as the pattern moves it
/// (BodyMotion::Pattern): the hip stands where the support leg's hip and knee angles put it over
/// the flat support foot, so the CoM is not laid on the designed symmetric path. The CoM then
/// passes the support foot the way the pattern carries it, and the ZMP with it.
class HumanGait : public RecordedGait {
public:
    HumanGait(const robot::RobotDescription& description, std::shared_ptr<const GaitCycle> cycle,
              WalkingGaitDesign design = {});

    std::string describe() const override;
};

/// Where the human cycle shipped with the program lives, below the resources folder
/// (resources::ResourceLocator finds it).
inline const std::filesystem::path kHumanCycleResource = "gait/human-like-cycle.csv";

} // namespace zmp::gait
