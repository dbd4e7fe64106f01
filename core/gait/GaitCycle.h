#pragma once
// One gait cycle of the six sagittal joint angles, read from a CSV file (issue 8: a gait from
// file, e.g. a person's recorded gait). docs/gait.md, "Gait from file", gives the format.

#include "robot/Topology.h"

#include "gait/PeriodicSpline.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace zmp::gait {

/// A malformed gait file: the message names the file, the line and, where it applies, the
/// column.
class GaitFileError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// A gait file that could not be read at all (missing, unreadable).
class GaitFileIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The sagittal joints a cycle gives, in robot::JointId order (LeftHip .. RightAnkle).
inline constexpr std::size_t kSagittalJoints = 6;
using SagittalAngles = std::array<double, kSagittalJoints>;

/// The column of a sagittal joint: "hip_left_deg", "knee_right_deg", ...
std::string cycleColumn(robot::JointId joint);

/// One cycle: phase 0 is the left heel strike (the left foot takes the load), 0.5 the right
/// heel strike. The angles are the robot's (robot/RobotDescription.h: hip flexion negative,
/// knee flexion positive, ankle dorsiflexion negative), interpolated by periodic cubic splines
/// in phase.
class GaitCycle {
public:
    /// Parses the CSV text of a cycle; `source` (e.g. the file's path) starts every message.
    /// Throws GaitFileError.
    static GaitCycle parse(std::string_view text, const std::string& source);
    /// A gait file's text, read within control::bounds::kTextFileBytes. Throws GaitFileIoError
    /// (cannot read) or GaitFileError (larger than the bound: /dev/zero).
    static std::string readText(const std::filesystem::path& path);
    /// Reads and parses a file. Throws GaitFileIoError (cannot read) or GaitFileError.
    static GaitCycle read(const std::filesystem::path& path);

    /// The angles (rad) at `phase` (any real number: the cycle repeats with period 1).
    SagittalAngles at(double phase) const;
    /// The mean angle (rad) of each joint over the cycle.
    const SagittalAngles& mean() const { return mean_; }
    /// Data rows in the file, and the cycle's length in the file (s; 0 when given in phase).
    std::size_t rows() const { return rows_; }
    double recordedPeriod_s() const { return period_s_; }
    const std::string& source() const { return source_; }

private:
    GaitCycle() = default;

    std::array<PeriodicSpline, kSagittalJoints> splines_;
    SagittalAngles mean_{};
    std::size_t rows_ = 0;
    double period_s_ = 0;
    std::string source_;
};

} // namespace zmp::gait
