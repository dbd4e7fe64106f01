#include "ConsoleOptions.h"

#include <QCommandLineParser>

namespace zmp::app {

std::optional<ConsoleOptions> parseConsoleOptions(const QStringList& arguments, QString* error,
                                                  QString* helpText) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Operator console for the sagittal-plane balance of a biped robot."));
    const QCommandLineOption help({"h", "help"}, QStringLiteral("Show this help."));
    const QCommandLineOption version({"v", "version"}, QStringLiteral("Show the version."));
    parser.addOption(help);
    parser.addOption(version);
    if (helpText) {
        *helpText = parser.helpText();
    }
    if (!parser.parse(arguments)) {
        *error = parser.errorText();
        return std::nullopt;
    }
    if (!parser.positionalArguments().isEmpty()) {
        *error =
            QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first());
        return std::nullopt;
    }
    ConsoleOptions options;
    options.showHelp = parser.isSet(help);
    options.showVersion = parser.isSet(version);
    return options;
}

} // namespace zmp::app
