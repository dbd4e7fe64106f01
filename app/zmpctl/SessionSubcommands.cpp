// What zmpctl session's subcommands share: opening a session with its warnings, FILE and the
// time range on the command line, the exit codes of a session's problems, JSON and numbers out.
#include "SessionSubcommands.h"
#include "CliOptions.h"
#include "Command.h"

#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"

#include <QFile>
#include <QJsonDocument>
#include <QLocale>

#include <cmath>
#include <cstdio>

namespace zmp::cli {

const QString kJsonOption = QStringLiteral("json");
const QString kFromOption = QStringLiteral("from");
const QString kToOption = QStringLiteral("to");

void throwAsExitCode(const session::SessionError& e) {
    if (e.kind() == session::SessionError::Kind::Io ||
        e.kind() == session::SessionError::Kind::Busy) {
        throw IoFailure(e.what());
    }
    throw UsageError(e.what());
}

std::string printable(const std::string& text) {
    return printable(QString::fromStdString(text)).toStdString(); // one escaping rule
}

std::string localPath(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

session::SessionReader openSession(const CliParser& parser) {
    return openSessionFile(parser.positional().at(1));
}

session::SessionReader openSessionFile(const QString& path) {
    try {
        session::SessionReader reader(localPath(path));
        for (const std::string& warning : reader.warnings()) { // read, but not all of it
            std::fprintf(stderr, "zmpctl session: warning: %s\n", printable(warning).c_str());
        }
        return reader;
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
}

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
        {kFromOption, QStringLiteral("Only samples from this session time on (s)."),
         QStringLiteral("S")},
        {kToOption, QStringLiteral("Only samples up to this session time (s)."),
         QStringLiteral("S")},
    };
}

session::SampleRange rangeOf(const CliParser& parser) {
    if (!parser.isSet(kFromOption) && !parser.isSet(kToOption)) {
        return session::SampleRange::all();
    }
    const double from = parser.number(kFromOption, 0, 0, 1e9);
    const double to = parser.number(kToOption, 1e9, 0, 1e9);
    if (from > to) {
        throw UsageError("--from must not be after --to");
    }
    return session::SampleRange::time(from, to);
}

QCommandLineOption sensorXOption() {
    return {QStringLiteral("sensor-x"),
            QStringLiteral("X_S, the force sensors' x (m); default: the session's sensor_x_m, "
                           "else 0.047 (the paper's robot)."),
            QStringLiteral("M")};
}

double sensorX(const CliParser& parser, const session::SessionReader& reader) {
    const QString option = QStringLiteral("sensor-x");
    if (parser.isSet(option)) {
        return parser.number(option, session::kPaperSensorX_m, 1e-4, 10);
    }
    if (const auto xs = session::recordedSensorX(reader.metadata())) {
        return *xs;
    }
    const auto& values = reader.metadata().values;
    throw UsageError(reader.path() + ": metadata sensor_x_m '" +
                     printable(values.at(session::metadata_key::kSensorX_m)) +
                     "' is not a positive length; give --sensor-x");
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

} // namespace zmp::cli
