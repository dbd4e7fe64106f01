#include "CliOptions.h"

#include "control/TextInput.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace zmp::cli {

CliParser::CliParser(const QString& command, const QString& description)
    : CliParser(QStringLiteral("zmpctl ") + command, description, true) {}

CliParser CliParser::forProgram(const QString& program, const QString& description) {
    return CliParser(program, description, false);
}

CliParser::CliParser(const QString& usage, const QString& description, bool skipCommandName)
    : usage_(usage)
    , skipCommandName_(skipCommandName) {
    parser_.setApplicationDescription(description);
    parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    options_.append(parser_.addHelpOption());
}

void CliParser::addOption(const QCommandLineOption& option) {
    parser_.addOption(option);
    options_.append(option);
}

void CliParser::addPositional(const QString& name, const QString& description) {
    parser_.addPositionalArgument(name, description);
}

void CliParser::allowRepeated(const QStringList& names) {
    repeatable_ += names;
}

void CliParser::addExclusive(const QStringList& names) {
    exclusive_.push_back(names);
}

QString CliParser::helpText() const {
    // Qt names the executable in the usage line; a subcommand's usage names the subcommand.
    QString text = parser_.helpText();
    static const QRegularExpression usageLine(QStringLiteral("^Usage: \\S+"));
    return text.replace(usageLine, QStringLiteral("Usage: ") + usage_);
}

namespace {

/// Marks an argument that is a negative number and no option's value ("session mark F -0 x"):
/// QCommandLineParser reads any "-..." as an option, so it is hidden from it behind this
/// character and given back as typed by positional().
constexpr QChar kNumberMark(0x1F);

bool looksNegativeNumber(const QString& a) {
    static const QRegularExpression number(QStringLiteral("^-(\\d|\\.\\d)"));
    return number.match(a).hasMatch();
}

} // namespace

bool CliParser::takesValue(const QString& typed) const {
    // "--name" or "-name" (ParseAsLongOptions), not "--name=value".
    QString name = typed;
    while (name.startsWith(QLatin1Char('-'))) {
        name.remove(0, 1);
    }
    return std::any_of(options_.cbegin(), options_.cend(), [&name](const QCommandLineOption& o) {
        return !o.valueName().isEmpty() && o.names().contains(name);
    });
}

bool CliParser::parse(const QStringList& arguments, int maxPositional) {
    QStringList withProgram = arguments;
    for (qsizetype i = 0; i < withProgram.size(); ++i) {
        if (withProgram[i] == QLatin1String("--")) {
            break; // the rest is positional already
        }
        const bool isValue = i > 0 && !withProgram[i - 1].contains(QLatin1Char('=')) &&
                             withProgram[i - 1].startsWith(QLatin1Char('-')) &&
                             takesValue(withProgram[i - 1]);
        if (!isValue && looksNegativeNumber(withProgram[i])) {
            withProgram[i].prepend(kNumberMark);
        }
    }
    withProgram.prepend(usage_.section(QLatin1Char(' '), 0, 0));
    if (!parser_.parse(withProgram)) {
        throw UsageError(printable(parser_.errorText()).toStdString());
    }
    if (parser_.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(helpText()), stdout);
        return false;
    }
    refuseOptionsAsValues();
    refuseDuplicates();
    refuseContradictions();
    // A subcommand's first positional argument is its own name.
    const QStringList rest = positional().mid(skipCommandName_ ? 1 : 0);
    if (rest.size() > maxPositional) {
        throw UsageError(QStringLiteral("unexpected argument '%1'")
                             .arg(printable(rest.at(maxPositional), 80))
                             .toStdString());
    }
    return true;
}

QStringList CliParser::positional() const {
    QStringList out = parser_.positionalArguments();
    for (QString& a : out) {
        if (a.startsWith(kNumberMark)) {
            a.remove(0, 1);
        }
    }
    return out;
}

void CliParser::refuseOptionsAsValues() const {
    // "--step-length --duration 1": Qt takes "--duration" as --step-length's value, and the
    // message then points at "1". The option typed without its value is the mistake.
    for (const QCommandLineOption& o : options_) {
        if (o.valueName().isEmpty()) {
            continue;
        }
        for (const QString& v : parser_.values(o.names().constLast())) {
            const QString name = v.section(QLatin1Char('='), 0, 0).mid(2);
            if (v.startsWith(QLatin1String("--")) && isOption(name)) {
                throw UsageError(QStringLiteral("%1 needs a value (it was followed by %2)")
                                     .arg(optionLabel(o.names().constLast()), optionLabel(name))
                                     .toStdString());
            }
        }
    }
}

bool CliParser::isOption(const QString& name) const {
    return std::any_of(options_.cbegin(), options_.cend(),
                       [&name](const QCommandLineOption& o) { return o.names().contains(name); });
}

void CliParser::refuseDuplicates() const {
    // optionNames() lists an option once each time it was given, under the alias typed.
    QStringList seen;
    for (const QString& typed : parser_.optionNames()) {
        QString name = typed;
        for (const QCommandLineOption& o : options_) {
            if (o.names().contains(typed)) {
                name = o.names().constLast();
            }
        }
        if (seen.contains(name) && !repeatable_.contains(name)) {
            const QStringList values = parser_.values(name);
            const QString which = values.size() > 1 ? QStringLiteral(" ('%1', then '%2')")
                                                          .arg(printable(values.at(0), 40),
                                                               printable(values.at(1), 40))
                                                    : QString();
            throw UsageError(QStringLiteral("%1 given more than once%2: give it once")
                                 .arg(optionLabel(name), which)
                                 .toStdString());
        }
        seen.append(name);
    }
}

void CliParser::refuseContradictions() const {
    for (const QStringList& group : exclusive_) {
        QStringList given;
        for (const QString& name : group) {
            if (parser_.isSet(name)) {
                given << optionLabel(name);
            }
        }
        if (given.size() > 1) {
            throw UsageError(QStringLiteral("%1 and %2 exclude each other")
                                 .arg(given.mid(0, given.size() - 1).join(QStringLiteral(", ")),
                                      given.constLast())
                                 .toStdString());
        }
    }
}

void refuseConstantHWithLaw(CliParser& parser) {
    parser.addExclusive({kConstantHOption, QStringLiteral("h-slope")});
    parser.addExclusive({kConstantHOption, QStringLiteral("h-intercept")});
}

void refuseBaudWithoutPort(const CliParser& parser) {
    if (parser.isSet(QStringLiteral("baud")) && !parser.isSet(QStringLiteral("port"))) {
        throw UsageError("--baud goes with --port");
    }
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

QString optionLabel(const QString& name) {
    return QStringLiteral("--") + (name == kConstantHOption ? QStringLiteral("h") : name);
}

QString printable(const QString& text, qsizetype limit) {
    const std::string shown =
        control::printable(text.toStdString(), limit > 0 ? static_cast<std::size_t>(limit)
                                                         : std::numeric_limits<std::size_t>::max());
    return QString::fromStdString(shown);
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
        throw UsageError(QStringLiteral("%1: '%2' is not a finite number")
                             .arg(optionLabel(name), parser_.value(name))
                             .toStdString());
    }
    if (v < min || v > max) {
        throw UsageError(QStringLiteral("%1: %2 is out of range [%3, %4]")
                             .arg(optionLabel(name), parser_.value(name))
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
        throw UsageError(QStringLiteral("%1: '%2' is not a whole number")
                             .arg(optionLabel(name), parser_.value(name))
                             .toStdString());
    }
    if (v < min || v > max) {
        throw UsageError(QStringLiteral("%1: %2 is out of range [%3, %4]")
                             .arg(optionLabel(name))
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
        throw UsageError(QStringLiteral("%1: '%2' is not one of %3")
                             .arg(optionLabel(name), v, choices.join(QStringLiteral(", ")))
                             .toStdString());
    }
    return v;
}

} // namespace zmp::cli
