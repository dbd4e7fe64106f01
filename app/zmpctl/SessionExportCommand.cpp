// zmpctl session export: a session's samples or events as CSV (docs/cli.md), never onto the
// recording itself.
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include "session/CsvExport.h"
#include "session/ExportOutput.h"

#include "control/Errors.h"
#include "control/TextFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>

namespace zmp::cli {

int runSessionExport(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session export"),
                     QStringLiteral("A session's samples (or events) as CSV, angles in degrees."));
    QList<QCommandLineOption> options = rangeOptions();
    options.append({QStringLiteral("output"),
                    QStringLiteral("Write the CSV to this file, not to standard output."),
                    QStringLiteral("OUT.csv")});
    options.append(
        {QStringLiteral("events"), QStringLiteral("Export the events, not the samples.")});
    if (!parseSub(parser, arguments, options)) {
        return Ok;
    }
    const bool events = parser.isSet(QStringLiteral("events"));
    if (events && (parser.isSet(kFromOption) || parser.isSet(kToOption))) {
        throw UsageError("--from and --to select samples; --events exports every event");
    }
    const session::SampleRange range = rangeOf(parser);
    // The output is never the recording (nor its -wal, -shm or -journal), however it is named:
    // a symlink or a hard link truncated the session to a CSV header. Checked before opening.
    std::optional<control::ReplacingFile> file;
    if (parser.isSet(QStringLiteral("output"))) {
        const std::string problem =
            session::exportOutputProblem(localPath(parser.value(QStringLiteral("output"))),
                                         localPath(parser.positional().at(1)));
        if (!problem.empty()) {
            throw UsageError("--output: " + problem);
        }
    }
    session::SessionReader reader = openSession(parser);
    std::ostream* out = &std::cout;
    // A write that failed names the file and the system's reason (a full disk: ENOSPC), read
    // from errno as the stream's write left it; nothing between that write and here sets it.
    const auto writeFailed = [&file, &parser](int error) {
        const std::string target =
            file ? parser.value(QStringLiteral("output")).toStdString() : "standard output";
        return IoFailure("cannot write " + target + ": " + std::strerror(error != 0 ? error : EIO) +
                         (file ? " (the file is as it was; nothing of the CSV is left)" : ""));
    };
    try {
        if (parser.isSet(QStringLiteral("output"))) {
            file.emplace(localPath(parser.value(QStringLiteral("output"))));
            out = &file->stream();
        }
        if (events) {
            session::exportEventsCsv(reader, *out);
        } else {
            session::exportSamplesCsv(reader, range, *out);
        }
        out->flush();
        if (!*out) {
            throw writeFailed(errno);
        }
        if (file) {
            file->commit(); // the whole CSV or, on a failure, none of it
        }
    } catch (const session::SessionError& e) {
        const int error = errno;
        if (e.kind() == session::SessionError::Kind::Io && !*out) {
            throw writeFailed(error); // the output, not the recording
        }
        throwAsExitCode(e);
    } catch (const control::FileError& e) {
        throw IoFailure(e.what());
    }
    return Ok;
}

} // namespace zmp::cli
