#include "CliOptions.h"

#include "Command.h"

#include <cmath>
#include <cstdio>

namespace zmp::cli {

CliParser::CliParser(const QString& command, const QString& description)
    : command_(command) {
    parser_.setApplicationDescription(description);
    parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser_.addHelpOption();
}

void CliParser::addOption(const QCommandLineOption& option) {
    parser_.addOption(option);
}

void CliParser::addPositional(const QString& name, const QString& description) {
    parser_.addPositionalArgument(name, description);
}

bool CliParser::parse(const QStringList& arguments, int maxPositional) {
    QStringList withProgram = arguments;
    withProgram.prepend(QStringLiteral("zmpctl"));
    if (!parser_.parse(withProgram)) {
        throw UsageError(parser_.errorText().toStdString());
    }
    if (parser_.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser_.helpText().replace(
                       QStringLiteral("zmpctl [options]"),
                       QStringLiteral("zmpctl %1 [options]").arg(command_))),
                   stdout);
        return false;
    }
    // The first positional argument is the subcommand's own name.
    const QStringList rest = parser_.positionalArguments().mid(1);
    if (rest.size() > maxPositional) {
        throw UsageError(
            QStringLiteral("unexpected argument '%1'").arg(rest.at(maxPositional)).toStdString());
    }
    return true;
}

QStringList renameConstantH(QStringList arguments) {
    for (QString& a : arguments) {
        if (a == QLatin1String("--h")) {
            a = QLatin1String("--") + kConstantHOption;
        } else if (a.startsWith(QLatin1String("--h="))) {
            a = QLatin1String("--") + kConstantHOption + a.mid(3);
        }
    }
    return arguments;
}

double parseNumber(const QString& text, bool* ok) {
    const double v = text.trimmed().toDouble(ok);
    if (*ok && !std::isfinite(v)) {
        *ok = false;
    }
    return v;
}

double CliParser::number(const QString& name, double fallback, double min, double max) const {
    if (!parser_.isSet(name)) {
        return fallback;
    }
    bool ok = false;
    const double v = parseNumber(parser_.value(name), &ok);
    if (!ok) {
        throw UsageError(QStringLiteral("--%1: '%2' is not a finite number")
                             .arg(name, parser_.value(name))
                             .toStdString());
    }
    if (v < min || v > max) {
        throw UsageError(QStringLiteral("--%1: %2 is out of range [%3, %4]")
                             .arg(name, parser_.value(name))
                             .arg(min)
                             .arg(max)
                             .toStdString());
    }
    return v;
}

long long CliParser::integer(const QString& name, long long fallback, long long min,
                             long long max) const {
    if (!parser_.isSet(name)) {
        return fallback;
    }
    bool ok = false;
    const long long v = parser_.value(name).trimmed().toLongLong(&ok);
    if (!ok) {
        throw UsageError(QStringLiteral("--%1: '%2' is not a whole number")
                             .arg(name, parser_.value(name))
                             .toStdString());
    }
    if (v < min || v > max) {
        throw UsageError(QStringLiteral("--%1: %2 is out of range [%3, %4]")
                             .arg(name)
                             .arg(v)
                             .arg(min)
                             .arg(max)
                             .toStdString());
    }
    return v;
}

QString CliParser::choice(const QString& name, const QString& fallback,
                          const QStringList& choices) const {
    if (!parser_.isSet(name)) {
        return fallback;
    }
    const QString v = parser_.value(name);
    if (!choices.contains(v)) {
        throw UsageError(QStringLiteral("--%1: '%2' is not one of %3")
                             .arg(name, v, choices.join(QStringLiteral(", ")))
                             .toStdString());
    }
    return v;
}

} // namespace zmp::cli
