#include "gait/HumanGait.h"

namespace zmp::gait {

HumanGait::HumanGait(const robot::RobotDescription& description,
                     std::shared_ptr<const GaitCycle> cycle, WalkingGaitDesign design)
    : RecordedGait(description, std::move(cycle), design, BodyMotion::Pattern) {}

std::string HumanGait::describe() const {
    return "human gait from " + cycle().source();
}

} // namespace zmp::gait
