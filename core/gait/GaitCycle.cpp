#include "gait/GaitCycle.h"

#include "control/Errors.h"
#include "control/TextFile.h"
#include "control/TextInput.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace zmp::gait {

namespace {

constexpr std::size_t kMinRows = 8;
constexpr double kMaxAngleDeg = 180;
/// How far the row that closes the cycle (phase 1) may be from the row at phase 0 (*our
/// choice*: a recorded cycle ends near where it starts; beyond this it is not one cycle).
constexpr double kSeamToleranceDeg = 5;
constexpr double kDegToRad = std::numbers::pi / 180;

std::string_view trim(std::string_view s) {
    const auto begin = s.find_first_not_of(" \t\r");
    if (begin == std::string_view::npos) {
        return {};
    }
    const auto end = s.find_last_not_of(" \t\r");
    return s.substr(begin, end - begin + 1);
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

std::string format(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

/// Builds the messages: "SOURCE:LINE, column 'NAME': WHAT".
struct Where {
    const std::string& source;

    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw GaitFileError(source + ":" + std::to_string(line) + ": " + what);
    }
    [[noreturn]] void fail(std::size_t line, std::string_view column,
                           const std::string& what) const {
        // The column's name is the file's: escaped, a hostile file writes no ESC to a terminal.
        throw GaitFileError(source + ":" + std::to_string(line) + ", column '" +
                            control::printable(column) + "': " + what);
    }
};

double number(const Where& where, std::size_t line, std::string_view column,
              std::string_view field) {
    const std::string text(field);
    if (text.empty()) {
        where.fail(line, column, "empty: a number is needed");
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) {
        where.fail(line, column, "not a number: '" + control::printable(text) + "'");
    }
    if (!std::isfinite(v) || errno == ERANGE) {
        where.fail(line, column, "not a finite number: '" + control::printable(text) + "'");
    }
    return v;
}

struct Row {
    std::size_t line = 0;
    double time = 0;
    SagittalAngles deg{};
};

} // namespace

std::string cycleColumn(robot::JointId joint) {
    static constexpr std::array<const char*, kSagittalJoints> kColumns = {
        "hip_left_deg",  "knee_left_deg",  "ankle_left_deg",
        "hip_right_deg", "knee_right_deg", "ankle_right_deg"};
    return kColumns.at(robot::index(joint));
}

std::string GaitCycle::readText(const std::filesystem::path& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) {
        throw GaitFileIoError(path.string() + ": cannot open the gait file: it is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw GaitFileIoError(path.string() +
                              ": cannot open the gait file: " + std::strerror(errno));
    }
    try {
        return control::readBounded(in, path.string());
    } catch (const control::InputError& e) {
        throw GaitFileError(e.what());
    } catch (const control::FileError&) {
        throw GaitFileIoError(path.string() + ": cannot read the gait file");
    }
}

GaitCycle GaitCycle::read(const std::filesystem::path& path) {
    return parse(readText(path), path.string());
}

GaitCycle GaitCycle::parse(std::string_view text, const std::string& source) {
    const Where where{source};
    std::optional<std::size_t> headerLine;
    std::vector<std::string_view> header;
    std::optional<std::size_t> timeColumn;
    bool byPhase = false;
    std::array<std::size_t, kSagittalJoints> angleColumn{};
    std::vector<Row> rows;

    std::size_t lineNumber = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto newline = text.find('\n', start);
        const std::string_view raw = text.substr(
            start, newline == std::string_view::npos ? std::string_view::npos : newline - start);
        start = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
        ++lineNumber;
        const std::string_view line = trim(raw);
        if (line.empty() || line.front() == '#') {
            continue;
        }
        const auto fields = splitFields(line);
        if (!headerLine) {
            headerLine = lineNumber;
            header = fields;
            // Each name once: a hash of the names, not a scan of all before it (a header of
            // 200,000 columns took minutes).
            std::unordered_map<std::string_view, std::size_t> columns;
            for (std::size_t c = 0; c < header.size(); ++c) {
                if (!columns.emplace(header[c], c).second) {
                    where.fail(lineNumber, header[c], "given twice in the header");
                }
                if (header[c] == "t_s" || header[c] == "phase") {
                    if (timeColumn) {
                        where.fail(lineNumber, header[c],
                                   "the header has both t_s and phase: give one");
                    }
                    timeColumn = c;
                    byPhase = header[c] == "phase";
                }
            }
            if (!timeColumn) {
                where.fail(lineNumber, "the header has no time column: t_s (seconds, increasing) "
                                       "or phase (0..1) is needed");
            }
            for (std::size_t j = 0; j < kSagittalJoints; ++j) {
                const std::string name = cycleColumn(static_cast<robot::JointId>(j));
                const auto found = columns.find(name);
                if (found == columns.end()) {
                    where.fail(lineNumber, name, "missing from the header");
                }
                angleColumn[j] = found->second;
            }
            continue;
        }
        if (fields.size() != header.size()) {
            where.fail(lineNumber,
                       std::to_string(fields.size()) + " fields, but the header (line " +
                           std::to_string(*headerLine) + ") has " + std::to_string(header.size()));
        }
        Row row;
        row.line = lineNumber;
        row.time = number(where, lineNumber, header[*timeColumn], fields[*timeColumn]);
        if (byPhase && (row.time < 0 || row.time > 1)) {
            where.fail(lineNumber, "phase", format(row.time) + " is outside 0..1");
        }
        if (!rows.empty() && !(row.time > rows.back().time)) {
            where.fail(lineNumber, header[*timeColumn],
                       format(row.time) + " does not come after the previous row's " +
                           format(rows.back().time) + " (it must increase strictly)");
        }
        for (std::size_t j = 0; j < kSagittalJoints; ++j) {
            const auto column = header[angleColumn[j]];
            const double v = number(where, lineNumber, column, fields[angleColumn[j]]);
            if (std::abs(v) > kMaxAngleDeg) {
                where.fail(lineNumber, column, format(v) + " deg is beyond ±180 deg");
            }
            row.deg[j] = v;
        }
        rows.push_back(row);
    }
    if (!headerLine) {
        throw GaitFileError(source + ": no header: the file has no line that is not a comment");
    }
    if (rows.size() < kMinRows) {
        throw GaitFileError(source + ":" + std::to_string(lineNumber) + ": only " +
                            std::to_string(rows.size()) + " data rows: a cycle needs at least " +
                            std::to_string(kMinRows));
    }

    GaitCycle cycle;
    cycle.rows_ = rows.size();
    cycle.source_ = source;
    // Phases: a t_s cycle spans its first to its last row, so its last row is phase 1, the
    // next cycle's phase 0.
    std::vector<double> phase(rows.size());
    if (byPhase) {
        for (std::size_t i = 0; i < rows.size(); ++i) {
            phase[i] = rows[i].time;
        }
    } else {
        cycle.period_s_ = rows.back().time - rows.front().time;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            phase[i] = (rows[i].time - rows.front().time) / cycle.period_s_;
        }
        phase.back() = 1.0;
    }
    // A row at phase 1 is phase 0 again: merged with a row at 0 (the mean of the two, which
    // must agree within the tolerance), or it becomes the row at 0.
    if (phase.back() == 1.0) {
        const Row last = rows.back();
        rows.pop_back();
        phase.pop_back();
        if (phase.front() == 0.0) {
            for (std::size_t j = 0; j < kSagittalJoints; ++j) {
                const double gap = last.deg[j] - rows.front().deg[j];
                if (std::abs(gap) > kSeamToleranceDeg) {
                    where.fail(last.line, header[angleColumn[j]],
                               format(last.deg[j]) + " deg where the cycle ends, but " +
                                   format(rows.front().deg[j]) + " deg where it starts (line " +
                                   std::to_string(rows.front().line) + "): one cycle ends within " +
                                   format(kSeamToleranceDeg) + " deg of where it starts");
                }
                rows.front().deg[j] += gap / 2;
            }
        } else {
            rows.insert(rows.begin(), last);
            phase.insert(phase.begin(), 0.0);
        }
    }
    for (std::size_t j = 0; j < kSagittalJoints; ++j) {
        std::vector<double> y(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            y[i] = rows[i].deg[j] * kDegToRad;
        }
        cycle.splines_[j] = PeriodicSpline(phase, std::move(y), 1.0);
        cycle.mean_[j] = cycle.splines_[j].mean();
    }
    return cycle;
}

SagittalAngles GaitCycle::at(double phase) const {
    SagittalAngles q{};
    for (std::size_t j = 0; j < kSagittalJoints; ++j) {
        q[j] = splines_[j](phase);
    }
    return q;
}

} // namespace zmp::gait
