#pragma once
// zmpctl session's subcommands that live in files of their own (registered in
// SessionCommand.cpp), and what they share.

#include "CliOptions.h"

#include "session/SessionError.h"
#include "session/SessionReader.h"

#include <QCommandLineOption>
#include <QJsonObject>
#include <QJsonValue>
#include <QList>

#include <QString>
#include <QStringList>

#include <string>

namespace zmp::cli {

int runSessionInfo(const QStringList& arguments);
int runSessionExport(const QStringList& arguments);
int runSessionMetrics(const QStringList& arguments);
int runSessionList(const QStringList& arguments);
int runSessionNote(const QStringList& arguments);
int runSessionMark(const QStringList& arguments);
int runSessionEstimate(const QStringList& arguments);
int runSessionRerun(const QStringList& arguments);

/// A session file's problem as zmpctl's exit codes: I/O is 5 (IoFailure), anything wrong with
/// the file or the request is bad input, 2 (UsageError).
[[noreturn]] void throwAsExitCode(const session::SessionError& e);

extern const QString kJsonOption; ///< --json
extern const QString kFromOption; ///< --from S
extern const QString kToOption;   ///< --to S

/// A path as the file system names it (the user's encoding).
std::string localPath(const QString& path);
/// Opens the session FILE (the first positional argument), its warnings on standard error.
session::SessionReader openSession(const CliParser& parser);
/// Opens the session file `path`, its warnings on standard error.
session::SessionReader openSessionFile(const QString& path);
/// The parser of `zmpctl session <sub>`: FILE plus the given options; false when --help.
bool parseSub(CliParser& parser, const QStringList& arguments,
              const QList<QCommandLineOption>& options);
/// --from and --to, and the range of samples they select.
QList<QCommandLineOption> rangeOptions();
session::SampleRange rangeOf(const CliParser& parser);
/// --sensor-x M, X_S for what is normalised by it (eqs. 9-10, 12).
QCommandLineOption sensorXOption();
/// X_S: --sensor-x, else the session's own sensor_x_m, else 0.047 m (the paper's robot).
/// Throws UsageError when the session's is not a length.
double sensorX(const CliParser& parser, const session::SessionReader& reader);
/// Shortest round-trip text of a number (locale-free).
QString number(double v);
/// A number in JSON, null where it is not finite.
QJsonValue jsonNumber(double v);
/// One compact JSON object on a line of standard output.
void printJson(const QJsonObject& object);

/// `text` safe to print on a terminal: control characters (ESC sequences in a file's name or a
/// note) escaped as cli::printable does.
std::string printable(const std::string& text);

} // namespace zmp::cli
