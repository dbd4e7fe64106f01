#pragma once
// The one command-line layer of zmpctl, zmp-console and zmp-robot-sim (docs/cli.md): options
// checked and refused alike (an unknown, duplicated or contradictory option is a usage error
// naming the options), the exit codes scripts rely on, and the errors that map onto them.

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <stdexcept>
#include <vector>

namespace zmp::cli {

/// The exit codes of the three programs (docs/cli.md). Scripts rely on them: never renumber.
enum ExitCode : int {
    Ok = 0,
    Failure = 1,  ///< an unexpected internal failure
    BadInput = 2, ///< a usage error or bad input (command line, file, model, parameter)
    Fell = 3,     ///< walk: the robot fell
    LinkLost = 4, ///< walk: the link to the robot was lost
    IoError = 5,  ///< a file could not be opened, read or written (standard output too)
    // 6-9 are the walk's (loop::exitCode)
    NoDisplay = 10, ///< zmp-console: no display could be opened
};

/// Thrown for a bad command line or bad input; main() prints it and exits with BadInput.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Thrown when a file cannot be opened, read or written; main() exits with IoError.
class IoFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A program's or a subcommand's parser: --help handled, errors thrown as UsageError.
class CliParser {
public:
    /// A zmpctl subcommand ("reference", "svr train"): its arguments start with the
    /// subcommand's own name, which parse() skips.
    CliParser(const QString& command, const QString& description);
    /// A program of its own ("zmp-console"): its arguments are the options alone.
    static CliParser forProgram(const QString& program, const QString& description);

    void addOption(const QCommandLineOption& option);
    void addPositional(const QString& name, const QString& description);
    /// These options may be given more than once (--push 2@1 --push 3@2); any other option
    /// given twice is refused, so that no value typed is silently dropped.
    void allowRepeated(const QStringList& names);
    /// At most one of these options may be given (--port, --tcp, --simulate).
    void addExclusive(const QStringList& names);

    /// Parses; throws UsageError on an unknown, duplicated or contradictory option, a missing
    /// value or a stray argument. Returns false when --help was asked for (the help text is
    /// printed on standard output).
    bool parse(const QStringList& arguments, int maxPositional = 0);

    bool isSet(const QString& name) const { return parser_.isSet(name); }
    QString value(const QString& name) const { return parser_.value(name); }
    QStringList values(const QString& name) const { return parser_.values(name); }
    /// The positional arguments, as typed (a negative number among them too: "-0", "-1.5").
    QStringList positional() const;
    QString helpText() const;

    /// The option's value as a finite number in [min, max]; `fallback` when not given.
    double number(const QString& name, double fallback, double min, double max) const;
    /// The option's value as an integer in [min, max]; `fallback` when not given.
    long long integer(const QString& name, long long fallback, long long min, long long max) const;
    /// The option's value, which must be one of `choices`; `fallback` when not given.
    QString choice(const QString& name, const QString& fallback, const QStringList& choices) const;

private:
    CliParser(const QString& usage, const QString& description, bool skipCommandName);
    void refuseDuplicates() const;
    /// An option given as another's value ("--step-length --duration 1"): that one needs a value.
    void refuseOptionsAsValues() const;
    /// Whether "--name" / "-name" as typed is an option that takes a value.
    bool takesValue(const QString& typed) const;
    /// Whether `name` (no dashes) is one of this parser's options.
    bool isOption(const QString& name) const;
    void refuseContradictions() const;

    QString usage_; ///< what the help's usage line names: "zmpctl reference", "zmp-console"
    bool skipCommandName_ = true;
    QCommandLineParser parser_;
    QList<QCommandLineOption> options_;
    QStringList repeatable_;
    std::vector<QStringList> exclusive_;
};

/// "--h" is the help option's long form for QCommandLineParser, so a parameter named "h" (the
/// constant H of eqs. 7-8) is parsed under this name: renameConstantH turns "--h V" and
/// "--h=V" into it first. Messages name it "--h" again (optionLabel).
inline const QString kConstantHOption = QStringLiteral("h-constant");
QStringList renameConstantH(QStringList arguments);
/// A constant H or the H law's line, not both: "--h" excludes "--h-slope" and "--h-intercept",
/// which go together (a law needs both). One rule for every command that takes them.
void refuseConstantHWithLaw(CliParser& parser);
/// --baud is the serial port's: without --port it would be silently ignored, so it is refused
/// (zmpctl walk and zmp-console alike). Call after parse().
void refuseBaudWithoutPort(const CliParser& parser);
/// "--NAME" as the user typed it (kConstantHOption is "--h").
QString optionLabel(const QString& name);

/// How much of an input an error message quotes: a malformed file's header or cell can be a
/// 16 MiB line, and the message must stay readable (the rest is shown as "...").
inline constexpr qsizetype kQuotedInputChars = 200;

/// Text from an input (a file, a recording, an argument), fit to print on a terminal:
/// control::printable's rule (C0, DEL and undecodable bytes as \xNN, C1 and U+FFFD as
/// \u{NNNN}, the rest kept), cut after `limit` characters ("..."; 0: no cut).
QString printable(const QString& text, qsizetype limit = 0);

/// Parses a number as given on a command line or in a CSV cell; nullopt-like `ok` flag.
double parseNumber(const QString& text, bool* ok);

} // namespace zmp::cli
