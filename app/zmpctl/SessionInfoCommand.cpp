// zmpctl session info: what a recorded session holds (metadata, counts, duration, steps).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include <QJsonObject>

#include <cstdio>

namespace zmp::cli {

int runSessionInfo(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session info"),
                     QStringLiteral("What a session holds: metadata, counts, duration, steps."));
    if (!parseSub(parser, arguments, {{kJsonOption, QStringLiteral("One JSON object.")}})) {
        return Ok;
    }
    session::SessionReader reader = openSession(parser);
    session::SessionSummary summary;
    try {
        summary = reader.summary();
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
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
    if (parser.isSet(kJsonOption)) {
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

} // namespace zmp::cli
