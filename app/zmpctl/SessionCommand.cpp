// zmpctl session: what a recorded session holds (info), its samples or events as CSV (export),
// and the paper's performance indexes over its steps (metrics, eqs. 12-13).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include "session/CsvExport.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionError.h"
#include "session/SessionReader.h"

#include "control/Errors.h"
#include "control/TextFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace zmp::cli {

namespace {

using session::SessionError;
using session::SessionReader;

const QString kJson = QStringLiteral("json");
const QString kFrom = QStringLiteral("from");
const QString kTo = QStringLiteral("to");

std::string localPath(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

// A session file's problems as zmpctl's exit codes: I/O is 5, anything wrong with the file is
// bad input, 2.
[[noreturn]] void rethrow(const SessionError& e) {
    if (e.kind() == SessionError::Kind::Io) {
        throw IoFailure(e.what());
    }
    throw UsageError(e.what());
}

SessionReader openSession(const CliParser& parser) {
    try {
        SessionReader reader(localPath(parser.positional().at(1)));
        for (const std::string& warning : reader.warnings()) { // read, but not all of it
            std::fprintf(stderr, "zmpctl session: warning: %s\n", printable(warning).c_str());
        }
        return reader;
    } catch (const SessionError& e) {
        rethrow(e);
    }
}

// The parser of `zmpctl session <sub>`: FILE plus the given options; false when --help.
bool parseSub(CliParser& parser, const QStringList& arguments,
              const QList<QCommandLineOption>& options) {
    parser.addPositional(QStringLiteral("FILE"), QStringLiteral("The session file (.db)."));
    for (const QCommandLineOption& option : options) {
        parser.addOption(option);
    }
    if (!parser.parse(arguments, 1)) {
        return false;
    }
    if (parser.positional().size() < 2) {
        throw UsageError("missing the session FILE");
    }
    return true;
}

QList<QCommandLineOption> rangeOptions() {
    return {
        {kFrom, QStringLiteral("Only samples from this session time on (s)."), QStringLiteral("S")},
        {kTo, QStringLiteral("Only samples up to this session time (s)."), QStringLiteral("S")},
    };
}

session::SampleRange rangeOf(const CliParser& parser) {
    if (!parser.isSet(kFrom) && !parser.isSet(kTo)) {
        return session::SampleRange::all();
    }
    const double from = parser.number(kFrom, 0, 0, 1e9);
    const double to = parser.number(kTo, 1e9, 0, 1e9);
    if (from > to) {
        throw UsageError("--from must not be after --to");
    }
    return session::SampleRange::time(from, to);
}

QString number(double v) {
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

QJsonValue jsonNumber(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

void printJson(const QJsonObject& object) {
    std::printf("%s\n", QJsonDocument(object).toJson(QJsonDocument::Compact).constData());
}

int runInfo(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session info"),
                     QStringLiteral("What a session holds: metadata, counts, duration, steps."));
    if (!parseSub(parser, arguments, {{kJson, QStringLiteral("One JSON object.")}})) {
        return Ok;
    }
    SessionReader reader = openSession(parser);
    session::SessionSummary summary;
    try {
        summary = reader.summary();
    } catch (const SessionError& e) {
        rethrow(e);
    }
    const session::SessionMetadata& m = reader.metadata();
    QJsonObject values;
    for (const auto& [key, value] : m.values) {
        values.insert(QString::fromStdString(key), QString::fromStdString(value));
    }
    const QJsonObject info{
        {"file", parser.positional().at(1)},
        {"schema_version", reader.schemaVersion()},
        {"software_version", QString::fromStdString(m.softwareVersion)},
        {"start_time_utc", QString::fromStdString(m.startTimeUtc)},
        {"robot_id", QString::fromStdString(m.robotId)},
        {"samples", static_cast<double>(summary.samples)},
        {"events", static_cast<double>(summary.events)},
        {"first_period", static_cast<double>(summary.firstPeriod)},
        {"last_period", static_cast<double>(summary.lastPeriod)},
        {"duration_s", summary.duration_s},
        {"steps", static_cast<double>(summary.steps)},
        {"metadata", values},
    };
    if (parser.isSet(kJson)) {
        printJson(info);
        return Ok;
    }
    for (const char* key :
         {"file", "schema_version", "software_version", "start_time_utc", "robot_id", "samples",
          "events", "first_period", "last_period", "duration_s", "steps"}) {
        const QJsonValue v = info.value(QLatin1String(key));
        // Strings are the recording's: escaped, they cannot drive the terminal.
        std::printf("%-18s %s\n", key,
                    qPrintable(v.isString() ? printable(v.toString()) : number(v.toDouble())));
    }
    for (auto it = values.begin(); it != values.end(); ++it) {
        // Long values (a robot description) are summarised; --json gives them whole.
        const QString value = it.value().toString();
        const bool shortLine = value.size() <= 60 && !value.contains(QLatin1Char('\n'));
        std::printf("%-18s %s\n", qPrintable(printable(it.key())),
                    qPrintable(shortLine ? printable(value)
                                         : QStringLiteral("(%1 characters)").arg(value.size())));
    }
    return Ok;
}

int runExport(const QStringList& arguments) {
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
    if (events && (parser.isSet(kFrom) || parser.isSet(kTo))) {
        throw UsageError("--from and --to select samples; --events exports every event");
    }
    const session::SampleRange range = rangeOf(parser);
    // The output is never the recording (nor its -wal, -shm or -journal), however it is named:
    // a symlink or a hard link truncated the session to a CSV header. Checked before opening.
    std::optional<control::ReplacingFile> file;
    if (parser.isSet(QStringLiteral("output"))) {
        const std::filesystem::path output = localPath(parser.value(QStringLiteral("output")));
        const std::filesystem::path recording = localPath(parser.positional().at(1));
        try {
            control::refuseOutputOnInput(output, {recording});
        } catch (const control::InputError& e) {
            throw UsageError(std::string("--output: ") + e.what());
        }
        // SQLite's companions, by name: they come and go, and one written over corrupts it.
        std::error_code error;
        const auto named = std::filesystem::weakly_canonical(output, error).string();
        const auto base = std::filesystem::weakly_canonical(recording, error).string();
        for (const char* suffix : {"-wal", "-shm", "-journal"}) {
            if (named == base + suffix) {
                throw UsageError("--output: " + output.string() + " is the recording's " +
                                 (suffix + 1) + " file: writing it would destroy the recording");
            }
        }
    }
    SessionReader reader = openSession(parser);
    std::ostream* out = &std::cout;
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
            throw IoFailure("the CSV could not be written");
        }
        if (file) {
            file->commit(); // the whole CSV or, on a failure, none of it
        }
    } catch (const SessionError& e) {
        rethrow(e);
    } catch (const control::FileError& e) {
        throw IoFailure(e.what());
    }
    return Ok;
}

// X_S for eq. 12: --sensor-x, else the session's own sensor_x_m, else the paper's robot's.
double sensorX(const CliParser& parser, const SessionReader& reader) {
    const QString option = QStringLiteral("sensor-x");
    if (parser.isSet(option)) {
        return parser.number(option, session::kPaperSensorX_m, 1e-4, 10);
    }
    const auto& values = reader.metadata().values;
    const auto it = values.find(session::metadata_key::kSensorX_m);
    if (it == values.end()) {
        return session::kPaperSensorX_m;
    }
    bool ok = false;
    const double v = parseNumber(QString::fromStdString(it->second), &ok);
    if (!ok || v <= 0) {
        throw UsageError(reader.path() + ": metadata sensor_x_m '" + it->second +
                         "' is not a positive length; give --sensor-x");
    }
    return v;
}

int runMetrics(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session metrics"),
                     QStringLiteral("XN_RMS and NM_RMS (eqs. 12-13) of each step and the walk."));
    QList<QCommandLineOption> options = rangeOptions();
    options.append({QStringLiteral("sensor-x"),
                    QStringLiteral("X_S, the force sensors' x (m); default: the session's "
                                   "sensor_x_m, else 0.047 (the paper's robot)."),
                    QStringLiteral("M")});
    options.append({kJson, QStringLiteral("One JSON object.")});
    if (!parseSub(parser, arguments, options)) {
        return Ok;
    }
    const session::SampleRange range = rangeOf(parser);
    SessionReader reader = openSession(parser);
    const double xs = sensorX(parser, reader);
    session::PerformanceAccumulator accumulator(xs);
    try {
        reader.forEachSample(range,
                             [&accumulator](const session::LoopSample& s) { accumulator.add(s); });
    } catch (const SessionError& e) {
        rethrow(e);
    }
    accumulator.finish();
    const session::WalkIndexes walk = accumulator.walk();
    std::size_t samples = 0;
    for (const auto& step : walk.steps) {
        samples += step.samples;
    }
    if (parser.isSet(kJson)) {
        QJsonArray perStep;
        for (const auto& step : walk.steps) {
            perStep.append(QJsonObject{{"step", step.step},
                                       {"samples", static_cast<double>(step.samples)},
                                       {"xn_rms", jsonNumber(step.xnRms)},
                                       {"nm_rms", jsonNumber(step.nmRms_deg)}});
        }
        printJson(QJsonObject{{"sensor_x_m", xs},
                              {"steps", static_cast<double>(walk.steps.size())},
                              {"samples", static_cast<double>(samples)},
                              {"xn_rms", jsonNumber(walk.xnRms)},
                              {"nm_rms", jsonNumber(walk.nmRms_deg)},
                              {"per_step", perStep}});
        return Ok;
    }
    std::printf("step,samples,xn_rms,nm_rms_deg\n");
    for (const auto& step : walk.steps) {
        std::printf("%d,%zu,%s,%s\n", step.step, step.samples, qPrintable(number(step.xnRms)),
                    qPrintable(number(step.nmRms_deg)));
    }
    if (!walk.steps.empty()) {
        std::printf("walk,%zu,%s,%s\n", samples, qPrintable(number(walk.xnRms)),
                    qPrintable(number(walk.nmRms_deg)));
    }
    return Ok;
}

struct Sub {
    const char* name;
    const char* summary;
    int (*run)(const QStringList&);
};

constexpr Sub kSubs[] = {
    {"info", "metadata, counts, duration and steps of a session", &runInfo},
    {"export", "its samples or events as CSV", &runExport},
    {"metrics", "XN_RMS and NM_RMS per step and for the walk (eqs. 12-13)", &runMetrics},
    {"list", "the sessions of a folder, from their summaries (list [DIR])", &runSessionList},
    {"note", "sets a closed session's note (note FILE TEXT)", &runSessionNote},
    {"mark", "adds a marker at a session time (mark FILE TIME TEXT)", &runSessionMark},
};

void printSubs(std::FILE* out) {
    std::fprintf(out, "Usage: zmpctl session <info|export|metrics|list|note|mark> ... [options]\n"
                      "       zmpctl session <subcommand> --help\n\n");
    for (const Sub& sub : kSubs) {
        std::fprintf(out, "  %-8s %s\n", sub.name, sub.summary);
    }
}

} // namespace

int runSession(const QStringList& arguments) {
    // arguments: {"session", SUB, ...}
    const QString sub = arguments.value(1);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printSubs(stdout);
        return Ok;
    }
    for (const Sub& s : kSubs) {
        if (sub == QLatin1String(s.name)) {
            return s.run(arguments.mid(1));
        }
    }
    printSubs(stderr);
    throw UsageError(sub.isEmpty() ? std::string("missing the subcommand (info, export, metrics)")
                                   : "unknown subcommand '" + sub.toStdString() + "'");
}

} // namespace zmp::cli
