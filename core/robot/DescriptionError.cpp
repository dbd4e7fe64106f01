#include "robot/DescriptionError.h"

namespace zmp::robot {

namespace {

std::string join(const std::string& path, const std::string& problem) {
    return path.empty() ? problem : path + ": " + problem;
}

} // namespace

DescriptionError::DescriptionError(std::string jsonPath, std::string problem)
    : std::runtime_error(join(jsonPath, problem))
    , path_(std::move(jsonPath))
    , problem_(std::move(problem)) {}

} // namespace zmp::robot
