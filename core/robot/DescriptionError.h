#pragma once

#include <stdexcept>
#include <string>

namespace zmp::robot {

/// A robot description that is malformed or inconsistent. `jsonPath()` names where the first
/// problem is ("joints[3].limits_rad"; empty for the document itself), `problem()` what it is;
/// what() gives both as "joints[3].limits_rad: min > max".
class DescriptionError : public std::runtime_error {
public:
    DescriptionError(std::string jsonPath, std::string problem);

    const std::string& jsonPath() const { return path_; }
    const std::string& problem() const { return problem_; }

private:
    std::string path_;
    std::string problem_;
};

/// A description file that could not be opened or read.
class DescriptionFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace zmp::robot
