// zmpctl session note FILE TEXT and zmpctl session mark FILE TIME TEXT: the operator's text
// into a closed session file (its note; a marker at a session time).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include "session/SessionAnnotator.h"

#include <QFile>

namespace zmp::cli {

namespace {

// FILE and the other positionals `names`; false when --help.
bool parseAnnotation(CliParser& parser, const QStringList& arguments, const QStringList& names) {
    parser.addPositional(QStringLiteral("FILE"), QStringLiteral("The session file (.db)."));
    for (const QString& name : names) {
        parser.addPositional(name, {});
    }
    if (!parser.parse(arguments, static_cast<int>(names.size()) + 1)) {
        return false;
    }
    if (parser.positional().size() < names.size() + 2) {
        throw UsageError(parser.positional().size() < 2
                             ? std::string("missing the session FILE")
                             : "missing " + names.at(parser.positional().size() - 2).toStdString());
    }
    return true;
}

} // namespace

int runSessionNote(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session note"),
                     QStringLiteral("Sets a closed session's note (\"\" clears it)."));
    if (!parseAnnotation(parser, arguments, {QStringLiteral("TEXT")})) {
        return Ok;
    }
    try {
        session::SessionAnnotator(localPath(parser.positional().at(1)))
            .setNote(parser.positional().at(2).toStdString());
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
    return Ok;
}

int runSessionMark(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session mark"),
                     QStringLiteral("Adds a marker: TEXT at session time TIME (s)."));
    if (!parseAnnotation(parser, arguments, {QStringLiteral("TIME"), QStringLiteral("TEXT")})) {
        return Ok;
    }
    bool ok = false;
    // + 0.0: "-0" is the session's start, stored as 0, not as a negative zero.
    const double time = parseNumber(parser.positional().at(2), &ok) + 0.0;
    if (!ok) {
        throw UsageError("TIME '" + printable(parser.positional().at(2).toStdString()) +
                         "' is not a number of seconds");
    }
    try {
        session::SessionAnnotator(localPath(parser.positional().at(1)))
            .addMarker(time, parser.positional().at(3).toStdString());
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
    return Ok;
}

} // namespace zmp::cli
