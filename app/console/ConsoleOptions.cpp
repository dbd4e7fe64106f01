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
    const QCommandLineOption gaitFile(
        QStringLiteral("gait-file"),
        QStringLiteral("Walk the gait cycle of this CSV file (docs/gait.md) instead of the "
                       "designed gait; checked against the default step length."),
        QStringLiteral("file.csv"));
    const QCommandLineOption noConnect(QStringLiteral("no-connect"),
                                       QStringLiteral("Do not connect at start."));
    const QCommandLineOption noRecord(QStringLiteral("no-record"),
                                      QStringLiteral("Do not record the session."));
    const QCommandLineOption recordTo(
        QStringLiteral("record"),
        QStringLiteral("Record the session into this file instead of the sessions folder."),
        QStringLiteral("file.db"));
    const QCommandLineOption walk(
        QStringLiteral("walk"),
        QStringLiteral("Once connected, stand the robot up and walk this many steps."),
        QStringLiteral("steps"));
    const QCommandLineOption exitAfterWalk(
        QStringLiteral("exit-after-walk"),
        QStringLiteral("With --walk: quit when the walk ends, print its summary as JSON (as "
                       "zmpctl walk --json) and exit with zmpctl walk's status (0 walked, 3 "
                       "fell, 4 link lost)."));
    const QCommandLineOption loopPriority(
        QStringLiteral("loop-priority"),
        QStringLiteral("Real-time (SCHED_FIFO) priority of the balance loop's thread, 1-99, or 0 "
                       "for normal scheduling (default 20; refused without CAP_SYS_NICE or "
                       "'ulimit -r', then normal, as the event log says)."),
        QStringLiteral("n"));
    for (const auto& o : {help, version, simulate, port, baud, tcp, robot, gaitFile, noConnect,
                          noRecord, recordTo, walk, exitAfterWalk, loopPriority}) {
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
    if (parser.isSet(noRecord) && parser.isSet(recordTo)) {
        *error = QStringLiteral("--record and --no-record exclude each other");
        return std::nullopt;
    }
    if (parser.isSet(walk) && parser.isSet(noConnect)) {
        *error = QStringLiteral("--walk needs the connection --no-connect leaves out");
        return std::nullopt;
    }
    if (parser.isSet(exitAfterWalk) && !parser.isSet(walk)) {
        *error = QStringLiteral("--exit-after-walk needs --walk N");
        return std::nullopt;
    }
    ConsoleOptions options;
    if (parser.isSet(walk)) {
        bool ok = false;
        options.walkSteps = parser.value(walk).toInt(&ok);
        if (!ok || options.walkSteps < 1 || options.walkSteps > 10000) {
            *error = QStringLiteral("--walk: '%1' is not a number of steps from 1 to 10000")
                         .arg(parser.value(walk));
            return std::nullopt;
        }
    }
    options.exitAfterWalk = parser.isSet(exitAfterWalk);
    if (parser.isSet(loopPriority)) {
        bool ok = false;
        options.loopPriority = parser.value(loopPriority).toInt(&ok);
        if (!ok || options.loopPriority < 0 || options.loopPriority > 99) {
            *error = QStringLiteral("--loop-priority: '%1' is not a priority from 0 to 99")
                         .arg(parser.value(loopPriority));
            return std::nullopt;
        }
    }
    options.recordPath = parser.value(recordTo);
    options.showHelp = parser.isSet(help);
    options.showVersion = parser.isSet(version);
    options.connectAtStart = !parser.isSet(noConnect);
    options.record = !parser.isSet(noRecord);
    options.robotFile = parser.value(robot);
    options.gaitFile = parser.value(gaitFile);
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
