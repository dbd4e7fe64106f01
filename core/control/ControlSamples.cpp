#include "control/ControlSamples.h"

#include "control/Errors.h"
#include "control/Sha256.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <iterator>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

namespace zmp::control {

namespace {

std::optional<std::size_t> column(const std::vector<std::string_view>& header,
                                  std::string_view name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == name) {
            return i;
        }
    }
    return std::nullopt;
}

} // namespace

ControlSamples readControlSamples(std::istream& in, const std::string& source, CsvTargets targets) {
    const std::string bytes = readBounded(in, source); // standard input may be /dev/zero
    std::istringstream text(bytes);
    LineReader reader(text, source);

    std::string headerLine;
    while (reader.next()) {
        const std::string_view line = trim(reader.line());
        if (!line.empty() && line.front() != '#') {
            headerLine = line;
            break;
        }
    }
    if (headerLine.empty()) {
        const std::string target = targets == CsvTargets::Required ? ",correction_rad" : "";
        reader.failFile("no header line (expected columns e_m,de_m" + target +
                        " or com_e_m,com_de_m" + target + ")");
    }
    const std::vector<std::string_view> header = splitCells(headerLine, ',');
    const auto need = [&](std::string_view name) {
        const auto index = column(header, name);
        if (!index) {
            reader.fail("the header has no column '" + std::string(name) + "'");
        }
        return *index;
    };
    // The features the header names: the ZMP's pair unless it has the CoM's error instead.
    const SvrFeatureNames com = featureNames(SvrFeatures::ComError);
    const bool hasComPair = column(header, com.error) || column(header, com.change);
    const bool hasZmpPair = column(header, featureNames(SvrFeatures::ZmpError).error) ||
                            column(header, featureNames(SvrFeatures::ZmpError).change);
    if (hasComPair && hasZmpPair) {
        reader.fail("both the ZMP's features (e_m, de_m) and the CoM's (com_e_m, com_de_m): "
                    "give one pair");
    }
    const SvrFeatures kind = hasComPair ? SvrFeatures::ComError : SvrFeatures::ZmpError;
    const std::size_t errorColumn = need(featureNames(kind).error);
    const std::size_t changeColumn = need(featureNames(kind).change);
    std::optional<std::size_t> targetColumn;
    double targetFactor = 1.0;
    if (targets == CsvTargets::Required) {
        const auto rad = column(header, "correction_rad");
        const auto deg = column(header, "correction_deg");
        if (rad && deg) {
            reader.fail("both correction_rad and correction_deg: give one target");
        }
        if (!rad && !deg) {
            reader.fail("the header has no target column 'correction_rad' or 'correction_deg'");
        }
        targetColumn = rad ? rad : deg;
        targetFactor = rad ? 1.0 : std::numbers::pi / 180.0;
    }

    std::vector<double> values; // row-major: e, Δe, target
    const std::size_t stride = targetColumn ? 3 : 2;
    while (reader.next()) {
        const std::string_view line = trim(reader.line());
        if (line.empty() || line.front() == '#') {
            continue;
        }
        const auto cells = splitCells(line, ',');
        if (cells.size() != header.size()) {
            reader.fail(std::to_string(cells.size()) + " cells where the header has " +
                        std::to_string(header.size()));
        }
        const auto cell = [&](std::size_t index) {
            const auto value = parseFinite(cells[index]);
            if (!value) {
                reader.fail("column " + printable(header[index]) + ": '" + printable(cells[index]) +
                            "' is not a finite number");
            }
            return *value;
        };
        values.push_back(cell(errorColumn));
        values.push_back(cell(changeColumn));
        if (targetColumn) {
            values.push_back(cell(*targetColumn) * targetFactor);
        }
    }

    ControlSamples samples;
    samples.kind = kind;
    const auto rows = static_cast<Eigen::Index>(values.size() / stride);
    samples.features.resize(rows, 2);
    if (targetColumn) {
        samples.targets_rad.resize(rows);
    }
    for (Eigen::Index i = 0; i < rows; ++i) {
        const std::size_t at = static_cast<std::size_t>(i) * stride;
        samples.features(i, 0) = values[at];
        samples.features(i, 1) = values[at + 1];
        if (targetColumn) {
            samples.targets_rad(i) = values[at + 2];
        }
    }
    samples.source = source;
    samples.sha256 = sha256Hex(bytes);
    return samples;
}

std::string controlSamplesCsv(const ControlSamples& samples) {
    const SvrFeatureNames names = featureNames(samples.kind);
    std::string text =
        std::string(names.error) + ',' + std::string(names.change) + ",correction_rad\n";
    for (Eigen::Index i = 0; i < samples.features.rows(); ++i) {
        text += formatShortest(samples.features(i, 0)) + ',' +
                formatShortest(samples.features(i, 1)) + ',' +
                formatShortest(samples.targets_rad(i)) + '\n';
    }
    return text;
}

ControlSamples loadControlSamples(const std::filesystem::path& path, CsvTargets targets) {
    return withInputFile(
        path, [&](std::istream& in) { return readControlSamples(in, path.string(), targets); });
}

} // namespace zmp::control
