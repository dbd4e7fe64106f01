#pragma once
// The robot description file (docs/robot-description.md): JSON, versioned, read strictly.

#include "robot/DescriptionError.h"
#include "robot/RobotDescription.h"

#include <filesystem>
#include <string_view>

namespace zmp::robot {

/// Parses a description. Throws DescriptionError naming the JSON path of the first problem:
/// a syntax error, an unknown or missing key, a value out of range, an inconsistency.
RobotDescription parseRobotDescription(std::string_view json);

/// Reads and parses a description file. Throws DescriptionFileError when it cannot be read,
/// DescriptionError when its content is refused.
RobotDescription loadRobotDescription(const std::filesystem::path& file);

/// The description of the paper's robot that ships in resources/robot/paper-robot.json (a copy of
/// it is compiled in, so that it needs no file at run time).
std::string_view paperRobotJson();
RobotDescription paperRobot();

} // namespace zmp::robot
