#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <istream>
#include <string>

namespace zmp::control {

/// Rows of controller inputs, and for training the correction each should give.
/// features: column 0 = e in metres, column 1 = Δe in metres (SvrController's features).
struct ControlSamples {
    Eigen::MatrixXd features;
    Eigen::VectorXd targets_rad; ///< empty when the file's targets were not asked for
    std::string source;          ///< where the rows came from (a path)
    std::string sha256;          ///< of the file's bytes, as sha256sum prints it
};

enum class CsvTargets { Required, Ignored };

/// A CSV with a header naming its columns: e_m and de_m, and for training correction_rad or
/// correction_deg (degrees are converted: inside, radians). Columns in any order, others
/// ignored; blank lines and lines starting with '#' skipped. InputError "source:line: what"
/// for a missing column, a short row or a cell that is not a finite number.
ControlSamples readControlSamples(std::istream& in, const std::string& source, CsvTargets targets);
ControlSamples loadControlSamples(const std::filesystem::path& path, CsvTargets targets);

} // namespace zmp::control
