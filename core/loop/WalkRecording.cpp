#include "loop/WalkRecording.h"

#include "loop/WalkOutcome.h"
#include "loop/WalkRun.h"

namespace zmp::loop {

std::string WalkRecording::gaitName(const GaitFile& file) {
    if (!file.cycle) {
        return "designed";
    }
    return (file.human ? "human: " : "") + file.label();
}

session::SessionMetadata WalkRecording::metadata(const robot::RobotDescription& robot,
                                                 const ParameterSet& parameters,
                                                 const std::string& target, const GaitFile& gait) {
    session::SessionMetadata m;
    m.robotId = robot.name;
    m.values[session::metadata_key::kSensorX_m] = std::to_string(robot.normalisation.xZmpM);
    m.values["parameters"] = parameters.toJson();
    m.values["target"] = target;
    m.values["gait"] = gaitName(gait);
    return m;
}

std::string WalkRecording::ending(const WalkRun* last) {
    if (!last) {
        return kNoWalk;
    }
    // A walk still under way when the recording closes: the program is ending under it.
    return machineName(last->isFinished() ? last->result().ended().outcome
                                          : WalkOutcome::Interrupted);
}

} // namespace zmp::loop
