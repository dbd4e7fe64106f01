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
    const QCommandLineOption watchdog(
        QStringLiteral("watchdog-ms"),
        QStringLiteral("Link loss after this long without a valid sensor frame (default: 3 of "
                       "the robot's periods, 30 ms at 100 Hz)."),
        QStringLiteral("ms"));
    for (const auto& o : {help, version, simulate, port, baud, tcp, robot, gaitFile, noConnect,
                          noRecord, recordTo, walk, exitAfterWalk, loopPriority, watchdog}) {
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
    // A whole number in [min, max] when given; false (with *error naming it) when not one.
    const auto wholeNumber = [&](const QCommandLineOption& o, int min, int max, const char* what,
                                 int* value) {
        if (!parser.isSet(o))
            return true;
        bool ok = false;
        const QString text = parser.value(o);
        const int v = text.toInt(&ok);
        if (!ok || v < min || v > max) {
            *error = QStringLiteral("--%1: '%2' is not %3 from %4 to %5")
                         .arg(o.names().constFirst(), text, QString::fromUtf8(what))
                         .arg(min)
                         .arg(max);
            return false;
        }
        *value = v;
        return true;
    };
    if (!wholeNumber(walk, 1, 10000, "a number of steps", &options.walkSteps) ||
        !wholeNumber(watchdog, 1, 60000, "a time in ms", &options.watchdogMs) ||
        !wholeNumber(loopPriority, 0, 99, "a priority", &options.loopPriority)) {
        return std::nullopt;
    }
    options.exitAfterWalk = parser.isSet(exitAfterWalk);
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
