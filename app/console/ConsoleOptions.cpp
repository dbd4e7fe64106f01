#include "ConsoleOptions.h"

#include <QCommandLineParser>

namespace zmp::app {

std::optional<ConsoleOptions> parseConsoleOptions(const QStringList& arguments, QString* error,
                                                  QString* helpText) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Operator console for the sagittal-plane balance of a biped robot. "
                       "Without --port or --tcp it connects to the built-in simulated robot."));
    const QCommandLineOption help({"h", "help"}, QStringLiteral("Show this help."));
    const QCommandLineOption version({"v", "version"}, QStringLiteral("Show the version."));
    const QCommandLineOption simulate(
        QStringLiteral("simulate"),
        QStringLiteral("Connect to the built-in simulated robot (the default)."));
    const QCommandLineOption port(
        QStringLiteral("port"),
        QStringLiteral("Connect to the robot on this serial port (name or path)."),
        QStringLiteral("dev"));
    const QCommandLineOption baud(QStringLiteral("baud"),
                                  QStringLiteral("Serial baud rate (default 115200)."),
                                  QStringLiteral("rate"));
    const QCommandLineOption tcp(
        QStringLiteral("tcp"), QStringLiteral("Connect to the robot through a TCP serial bridge."),
        QStringLiteral("host:port"));
    const QCommandLineOption robot(
        QStringLiteral("robot"),
        QStringLiteral("Robot description file (default: the paper's robot)."),
        QStringLiteral("file.json"));
    const QCommandLineOption noConnect(QStringLiteral("no-connect"),
                                       QStringLiteral("Do not connect at start."));
    const QCommandLineOption noRecord(QStringLiteral("no-record"),
                                      QStringLiteral("Do not record the session."));
    for (const auto& o : {help, version, simulate, port, baud, tcp, robot, noConnect, noRecord}) {
        parser.addOption(o);
    }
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
    if (int(parser.isSet(simulate)) + int(parser.isSet(port)) + int(parser.isSet(tcp)) > 1) {
        *error = QStringLiteral("--simulate, --port and --tcp exclude each other");
        return std::nullopt;
    }
    ConsoleOptions options;
    options.showHelp = parser.isSet(help);
    options.showVersion = parser.isSet(version);
    options.connectAtStart = !parser.isSet(noConnect);
    options.record = !parser.isSet(noRecord);
    options.robotFile = parser.value(robot);
    if (parser.isSet(port)) {
        options.target.kind = ConnectionTarget::Kind::Serial;
        options.target.port = parser.value(port);
        bool ok = true;
        options.target.baud = parser.isSet(baud) ? parser.value(baud).toInt(&ok) : 115200;
        if (!ok || options.target.baud <= 0) {
            *error = QStringLiteral("--baud: '%1' is not a positive whole number")
                         .arg(parser.value(baud));
            return std::nullopt;
        }
    } else if (parser.isSet(tcp)) {
        try {
            options.target = tcpTarget(parser.value(tcp));
        } catch (const TargetError& e) {
            *error = QStringLiteral("--tcp: %1").arg(QString::fromUtf8(e.what()));
            return std::nullopt;
        }
    }
    return options;
}

} // namespace zmp::app
