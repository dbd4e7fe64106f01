#pragma once

#include "control/SvrFeatures.h"

#include <Eigen/Core>

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace zmp::control {

/// A file that gave rows (a recorded session), and how many, in the order of the rows.
struct SampleFile {
    std::filesystem::path path;
    Eigen::Index rows = 0;
};

/// Rows of controller inputs, and for training the correction each should give.
/// features: column 0 = the error in metres, column 1 = its change over the period in metres;
/// of the ZMP (e, Δe: the paper's) or of the CoM, as `kind` says (SvrController's features).
struct ControlSamples {
    SvrFeatures kind = SvrFeatures::ZmpError;
    Eigen::MatrixXd features;
    Eigen::VectorXd targets_rad; ///< empty when the file's targets were not asked for
    /// Where the rows came from: the CSV's path, or what gathered them from `files`.
    std::string source;
    /// Of the CSV's bytes, as sha256sum prints it; for rows gathered from files, of their
    /// controlSamplesCsv() text (what --save-rows writes).
    std::string sha256;
    /// The files the rows were gathered from, when not one CSV (training writes over none).
    std::vector<SampleFile> files;
};

/// The rows as a CSV that readControlSamples reads back to the same numbers: the header
/// "e_m,de_m,correction_rad" (or "com_e_m,com_de_m,correction_rad"), then one row a line, each
/// number in its shortest round-trip form,
/// "\n" line ends. Requires targets.
std::string controlSamplesCsv(const ControlSamples& samples);

enum class CsvTargets { Required, Ignored };

/// A CSV with a header naming its columns: e_m and de_m, or com_e_m and com_de_m (not both
/// pairs), and for training correction_rad or correction_deg (degrees are converted: inside,
/// radians). Columns in any order, others ignored; blank lines and lines starting with '#' skipped.
/// InputError "source:line: what" for a missing column, a short row or a cell that is not a finite
/// number.
ControlSamples readControlSamples(std::istream& in, const std::string& source, CsvTargets targets);
ControlSamples loadControlSamples(const std::filesystem::path& path, CsvTargets targets);

} // namespace zmp::control
