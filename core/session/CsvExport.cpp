#include "session/CsvExport.h"

#include "session/SessionReader.h"
#include "session/SessionSchema.h"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

namespace zmp::session {

namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

bool isAngle(const SampleColumn& c) {
    return c.unit == "rad";
}

void appendNumber(std::string& line, double v) {
    if (std::isnan(v)) {
        return; // an empty cell: what spreadsheets and pandas read as missing
    }
    std::array<char, 32> text{};
    const auto [end, ec] = std::to_chars(text.data(), text.data() + text.size(), v);
    line.append(text.data(), ec == std::errc() ? end : text.data());
}

void appendNumber(std::string& line, std::int64_t v) {
    line += std::to_string(v);
}

double sessionTime_s(std::int64_t time_ns, std::int64_t origin_ns) {
    // A division, not a product by 1e-9: the nearest double to the exact time, which prints
    // shortest (30000001 ns -> 0.030000001).
    return static_cast<double>(time_ns - origin_ns) / 1e9;
}

void writeLine(std::ostream& out, const std::string& line, const SessionReader& reader) {
    out << line << '\n';
    if (!out) {
        throw SessionError(SessionError::Kind::Io,
                           "exporting " + reader.path() + ": the output cannot be written");
    }
}

} // namespace

std::string sampleCsvHeader(int schemaVersion) {
    std::string header = "t_s";
    for (const SampleColumn& c : sampleColumns(schemaVersion)) {
        header += ',';
        header += isAngle(c) ? c.name.substr(0, c.name.size() - 3) + "deg" : c.name;
    }
    return header;
}

std::string sampleCsvRow(const LoopSample& sample, std::int64_t timeOrigin_ns, int schemaVersion) {
    std::string line;
    line.reserve(512);
    appendNumber(line, sessionTime_s(sample.arrival_ns, timeOrigin_ns));
    for (const SampleColumn& c : sampleColumns(schemaVersion)) {
        line += ',';
        if (c.integer) {
            appendNumber(line, c.getInteger(sample));
        } else {
            // SI inside, degrees at this edge.
            appendNumber(line,
                         isAngle(c) ? c.getReal(sample) * kDegreesPerRadian : c.getReal(sample));
        }
    }
    return line;
}

std::string eventCsvHeader() {
    return "t_s,time_ns,period,kind,text";
}

std::string eventCsvRow(const SessionEvent& event, std::int64_t timeOrigin_ns) {
    std::string line;
    appendNumber(line, sessionTime_s(event.time_ns, timeOrigin_ns));
    line += ',';
    appendNumber(line, event.time_ns);
    line += ',';
    line += std::to_string(event.period);
    line += ',';
    line += eventKindName(event.kind);
    line += ",\"";
    for (const char ch : event.text) {
        if (ch == '"') {
            line += '"';
        }
        line += ch;
    }
    line += '"';
    return line;
}

std::size_t exportSamplesCsv(SessionReader& reader, const SampleRange& range, std::ostream& out) {
    return exportSamplesCsv(reader, range, out, {}).rows;
}

ExportResult exportSamplesCsv(SessionReader& reader, const SampleRange& range, std::ostream& out,
                              const ExportProgress& progress) {
    // The reader's row loop has no way out but an exception: this one, caught right here.
    struct Stopped {};
    writeLine(out, sampleCsvHeader(reader.schemaVersion()), reader);
    ExportResult result;
    const std::int64_t origin = reader.timeOrigin_ns();
    try {
        reader.forEachSample(range, [&](const LoopSample& s) {
            writeLine(out, sampleCsvRow(s, origin, reader.schemaVersion()), reader);
            ++result.rows;
            if (progress && !progress(s, result.rows)) {
                throw Stopped{};
            }
        });
    } catch (const Stopped&) {
        return result;
    }
    result.complete = true;
    return result;
}

std::size_t exportEventsCsv(SessionReader& reader, std::ostream& out) {
    writeLine(out, eventCsvHeader(), reader);
    std::size_t rows = 0;
    const std::int64_t origin = reader.timeOrigin_ns();
    reader.forEachEvent([&](const SessionEvent& e) {
        writeLine(out, eventCsvRow(e, origin), reader);
        ++rows;
    });
    return rows;
}

} // namespace zmp::session
