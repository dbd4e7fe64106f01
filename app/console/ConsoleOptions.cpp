#include "ConsoleOptions.h"

#include "CliOptions.h"
#include "KeyOption.h"

namespace zmp::app {

std::optional<ConsoleOptions> parseConsoleOptions(const QStringList& arguments) {
    auto parser = cli::CliParser::forProgram(
        QStringLiteral("zmp-console"),
        QStringLiteral("Operator console for the sagittal-plane balance of a biped robot. "
                       "Without --simulate, --port or --tcp it connects to the last target it "
                       "connected to (the built-in simulated robot the first time)."));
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
    const QCommandLineOption record(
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
    const QCommandLineOption replay(
        QStringLiteral("replay"),
        QStringLiteral("Replay this recorded session (a window of its own, no robot connected: "
                       "the robot's options do not go with it)."),
        QStringLiteral("file.db"));
    for (const auto& o : {version, simulate, port, baud, tcp, robot, gaitFile, noConnect, noRecord,
                          record, walk, exitAfterWalk, loopPriority, watchdog, replay}) {
        parser.addOption(o);
    }
    const auto name = [](const QCommandLineOption& o) {
        return o.names().constLast();
    };
    parser.addOption(cli::keyOption());
    parser.addExclusive({name(simulate), name(port), name(tcp)});
    parser.addExclusive({name(record), name(noRecord)});
    if (!parser.parse(arguments)) {
        return std::nullopt; // --help, printed
    }
    if (parser.isSet(name(walk)) && parser.isSet(name(noConnect))) {
        throw cli::UsageError("--walk needs the connection --no-connect leaves out");
    }
    if (parser.isSet(name(exitAfterWalk)) && !parser.isSet(name(walk))) {
        throw cli::UsageError("--exit-after-walk needs --walk N");
    }
    if (parser.isSet(name(replay))) {
        for (const auto& o : {simulate, port, baud, tcp, gaitFile, record, walk, exitAfterWalk}) {
            if (parser.isSet(name(o))) {
                throw cli::UsageError("--" + name(o).toStdString() +
                                      " commands a robot; --replay plays a recording and "
                                      "connects to none");
            }
        }
    }
    cli::refuseBaudWithoutPort(parser);
    ConsoleOptions options;
    options.walkSteps = static_cast<int>(parser.integer(name(walk), 0, 1, 10000));
    options.watchdogMs = static_cast<int>(parser.integer(name(watchdog), 0, 1, 60000));
    options.loopPriority = static_cast<int>(parser.integer(name(loopPriority), 20, 0, 99));
    options.exitAfterWalk = parser.isSet(name(exitAfterWalk));
    options.recordPath = parser.value(name(record));
    options.showVersion = parser.isSet(name(version));
    options.connectAtStart = !parser.isSet(name(noConnect));
    options.record = !parser.isSet(name(noRecord));
    options.robotFile = parser.value(name(robot));
    options.gaitFile = parser.value(name(gaitFile));
    options.replayPath = parser.value(name(replay));
    if (parser.isSet(name(port))) {
        options.target.kind = ConnectionTarget::Kind::Serial;
        options.target.port = parser.value(name(port));
        options.target.baud = static_cast<qint32>(parser.integer(name(baud), 115200, 50, 4000000));
    } else if (parser.isSet(name(tcp))) {
        try {
            options.target = tcpTarget(parser.value(name(tcp)));
        } catch (const TargetError& e) {
            throw cli::UsageError(std::string("--tcp: ") + e.what());
        }
    }
    options.targetGiven =
        parser.isSet(name(simulate)) || parser.isSet(name(port)) || parser.isSet(name(tcp));
    options.target.key = cli::keyFromOption(parser);
    options.target.keyFile = parser.value(QStringLiteral("key"));
    return options;
}

} // namespace zmp::app
