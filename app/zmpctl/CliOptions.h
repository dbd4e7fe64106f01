#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

namespace zmp::cli {

/// A subcommand's parser: --help handled, errors thrown as UsageError naming the subcommand.
class CliParser {
public:
    CliParser(const QString& command, const QString& description);

    void addOption(const QCommandLineOption& option);
    void addPositional(const QString& name, const QString& description);

    /// Parses; throws UsageError on an unknown option, a missing value or a stray argument.
    /// Returns false when --help was asked for (the help text is printed).
    bool parse(const QStringList& arguments, int maxPositional = 0);

    bool isSet(const QString& name) const { return parser_.isSet(name); }
    QString value(const QString& name) const { return parser_.value(name); }
    QStringList values(const QString& name) const { return parser_.values(name); }
    QStringList positional() const { return parser_.positionalArguments(); }

    /// The option's value as a finite number in [min, max]; `fallback` when not given.
    double number(const QString& name, double fallback, double min, double max) const;
    /// The option's value as an integer in [min, max]; `fallback` when not given.
    long long integer(const QString& name, long long fallback, long long min, long long max) const;
    /// The option's value, which must be one of `choices`; `fallback` when not given.
    QString choice(const QString& name, const QString& fallback, const QStringList& choices) const;

private:
    QString command_;
    QCommandLineParser parser_;
};

/// "--h" is the help option's long form for QCommandLineParser, so a parameter named "h" (the
/// constant H of eqs. 7-8) is parsed under this name: renameConstantH turns "--h V" and
/// "--h=V" into it first.
inline const QString kConstantHOption = QStringLiteral("h-constant");
QStringList renameConstantH(QStringList arguments);

/// Parses a number as given on a command line or in a CSV cell; nullopt-like `ok` flag.
double parseNumber(const QString& text, bool* ok);

} // namespace zmp::cli
