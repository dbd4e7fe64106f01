#pragma once

#include "session/LoopSample.h"
#include "session/SessionEvent.h"
#include "session/SessionSchema.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace zmp::session {

class SessionReader;
struct SampleRange;

/// The samples' CSV header: t_s (session time), then every column of the samples table in its
/// order, angles renamed from _rad to _deg. Every column names its unit (docs/session-format.md).
/// `schemaVersion`: the columns a file of that version has (an old file's export has no column
/// it never recorded).
std::string sampleCsvHeader(int schemaVersion = kSchemaVersion);
/// One sample as a CSV line (no newline): angles in degrees, NaN as an empty cell, numbers in
/// the shortest form that reads back to the same double.
std::string sampleCsvRow(const LoopSample& sample, std::int64_t timeOrigin_ns,
                         int schemaVersion = kSchemaVersion);

/// The events' CSV header: t_s, time_ns, period, kind, text.
std::string eventCsvHeader();
/// One event as a CSV line (no newline); the text quoted as RFC 4180 says.
std::string eventCsvRow(const SessionEvent& event, std::int64_t timeOrigin_ns);

/// Writes the header and every sample of `range` to `out`; returns the rows written. Throws
/// SessionError (Io) when `out` fails.
std::size_t exportSamplesCsv(SessionReader& reader, const SampleRange& range, std::ostream& out);

/// Asked after each row written (the row's sample, the rows written so far): false stops the
/// export after that row (the console's Cancel).
using ExportProgress = std::function<bool(const LoopSample& sample, std::size_t rows)>;
/// The rows an export wrote, and whether it wrote all of them (false: its progress stopped it).
struct ExportResult {
    std::size_t rows = 0;
    bool complete = false;
};
/// The same export (the same header and rows: one code path for zmpctl and the console), asking
/// `progress` after each row.
ExportResult exportSamplesCsv(SessionReader& reader, const SampleRange& range, std::ostream& out,
                              const ExportProgress& progress);
/// Writes the header and every event to `out`; returns the rows written.
std::size_t exportEventsCsv(SessionReader& reader, std::ostream& out);

} // namespace zmp::session
