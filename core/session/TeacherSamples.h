#pragma once

#include "control/ControlSamples.h"

#include <filesystem>
#include <vector>

namespace zmp::session {

/// The most rows gathered from sessions (an hour of walking at 100 Hz is 360,000): the bound
/// on what training reads.
inline constexpr Eigen::Index kMaxTeacherRows = 2'000'000;

/// Training rows from recorded walks under a teacher (docs/controller.md, "Training from
/// sessions"): every walking sample (isWalkingState) while the parameter set in force named the
/// PD controller gives one row, its e and Δe -> the correction as recorded (after the output
/// stage, as the teacher drove the robot); under the CoM-state PD ("com"), its CoM error and
/// that error's change -> the correction (the rows' kind says which). Sessions in the order
/// given, each's samples in recording order. `files` names each session and its rows; `sha256`
/// is that of the rows' controlSamplesCsv() text; `source` is "sessions".
/// SessionError for a file that is not a readable session; control::InputError naming the
/// file for a session without a teacher's walk (saying which controller it had instead), for
/// walks of both teachers (an SVR learns one), for a com walk in a file of schema < 3 (no CoM
/// error recorded), and for more than kMaxTeacherRows rows in all.
control::ControlSamples teacherSamples(const std::vector<std::filesystem::path>& sessions);

} // namespace zmp::session
