// zmpctl session list [DIR] [--json]: the sessions of a folder, from each file's metadata
// (the summary written when its recording closed), without reading samples.
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include "session/SessionCatalog.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace zmp::cli {

namespace {

QJsonValue jsonText(const std::string& text) {
    return text.empty() ? QJsonValue(QJsonValue::Null) : QJsonValue(QString::fromStdString(text));
}

// The keys of docs/cli.md (and the interfaces scripts rely on): file, start_utc, duration_s,
// reference, steps, ended, xn_rms, nm_rms, note; and the rest of the summary.
QJsonObject jsonOf(const session::CatalogEntry& e) {
    QJsonObject o{{"file", QString::fromStdString(e.file)},
                  {"schema_version", e.schemaVersion},
                  {"closed", e.closed},
                  {"ended", QString::fromStdString(session::endingOf(e))},
                  {"note", jsonText(e.note)},
                  {"problem", jsonText(e.problem)}};
    const session::RecordingSummary s = e.summary.value_or(session::RecordingSummary{});
    o.insert("start_utc", jsonText(s.startUtc));
    o.insert("duration_s", e.summary ? jsonNumber(s.duration_s) : QJsonValue());
    o.insert("robot", jsonText(s.robot));
    o.insert("gait", jsonText(s.gait));
    o.insert("reference", jsonText(s.reference));
    o.insert("alpha", jsonNumber(s.alpha));
    o.insert("h_mode", jsonText(s.hMode));
    o.insert("h", jsonNumber(s.h));
    o.insert("h_slope", jsonNumber(s.hSlope));
    o.insert("h_intercept", jsonNumber(s.hIntercept));
    o.insert("controller", jsonText(s.controller));
    o.insert("steps", e.summary ? QJsonValue(static_cast<double>(s.steps)) : QJsonValue());
    o.insert("xn_rms", jsonNumber(s.xnRms));
    o.insert("nm_rms", jsonNumber(s.nmRms_deg));
    return o;
}

QString cell(const QJsonValue& v) {
    if (v.isDouble()) {
        return QString::number(v.toDouble(), 'g', 4); // QString::number is locale-free
    }
    return v.isString() ? QString::fromStdString(printable(v.toString().toStdString()))
                        : QStringLiteral("-");
}

void printTable(const QJsonArray& sessions) {
    std::printf("%-32s %-24s %10s %5s %-9s %-14s %7s %7s  %s\n", "file", "start_utc", "duration_s",
                "steps", "reference", "ended", "xn_rms", "nm_rms", "note");
    for (const QJsonValue& v : sessions) {
        const QJsonObject o = v.toObject();
        const std::string name =
            std::filesystem::path(o.value("file").toString().toStdString()).filename().string();
        std::printf("%-32s %-24s %10s %5s %-9s %-14s %7s %7s  %s\n", printable(name).c_str(),
                    qPrintable(cell(o.value("start_utc"))), qPrintable(cell(o.value("duration_s"))),
                    qPrintable(cell(o.value("steps"))), qPrintable(cell(o.value("reference"))),
                    qPrintable(cell(o.value("ended"))), qPrintable(cell(o.value("xn_rms"))),
                    qPrintable(cell(o.value("nm_rms"))), qPrintable(cell(o.value("note"))));
        if (o.value("problem").isString()) {
            std::printf("  %s\n", qPrintable(cell(o.value("problem"))));
        }
    }
}

} // namespace

int runSessionList(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session list"),
                     QStringLiteral("The sessions (*.db) of a folder, from their summaries."));
    parser.addPositional(QStringLiteral("DIR"), QStringLiteral("The folder (default: this one)."));
    parser.addOption({QStringLiteral("json"), QStringLiteral("One JSON object.")});
    if (!parser.parse(arguments, 1)) {
        return Ok;
    }
    const QString folder = parser.positional().value(1, QStringLiteral("."));
    std::vector<session::CatalogEntry> entries;
    std::size_t leftOut = 0;
    try {
        entries = session::listSessions(QFile::encodeName(folder).toStdString(), 100000, &leftOut);
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
    QJsonArray sessions;
    for (const session::CatalogEntry& e : entries) {
        sessions.append(jsonOf(e));
    }
    if (parser.isSet(QStringLiteral("json"))) {
        const QJsonObject o{
            {"folder", folder}, {"sessions", sessions}, {"left_out", static_cast<double>(leftOut)}};
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
    } else {
        printTable(sessions);
        if (leftOut > 0) {
            std::printf("(%zu more files not listed)\n", leftOut);
        }
    }
    std::fflush(stdout);
    if (std::ferror(stdout)) {
        throw IoFailure("the listing could not be written");
    }
    return Ok;
}

} // namespace zmp::cli
