// zmpctl walk: connect, stand, walk N steps with a reference and a controller, and report how
// it went (docs/cli.md). The same loop, pipeline and link as the console, without a window.
#include "CliOptions.h"
#include "Command.h"
#include "ConnectionTarget.h"
#include "DefaultSvr.h"
#include "GaitOption.h"
#include "KeyOption.h"
#include "TerminationSignals.h"
#include "WalkOptions.h"

#include "control/Errors.h"
#include "control/SvrController.h"
#include "core/Version.h"
#include "loop/BalanceParameters.h"
#include "loop/GaitFile.h"
#include "loop/LoopThread.h"
#include "loop/RecorderSink.h"
#include "loop/WalkRecording.h"
#include "loop/WalkRun.h"
#include "robot/DescriptionLoader.h"
#include "session/Recorder.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace zmp::cli {

int runWalk(const QStringList& arguments) {
    auto model = loop::makeBalanceParameterModel();
    CliParser parser(
        QStringLiteral("walk"),
        QStringLiteral("Stands the robot up, walks it and prints how it went. Exit codes: "
                       "0 walked, 3 fell, 4 link lost, timed out or no robot, 6 the robot held "
                       "by itself, 7 stopped, 8 emergency stop, 130 interrupted (SIGINT, "
                       "SIGTERM), 2 usage or bad input, 5 a file error."));
    parser.addOption(
        {"port", "Serial port of the robot (name or path; pseudo-terminals by path).", "dev"});
    parser.addOption({"baud", "Serial baud rate (default 115200).", "rate"});
    parser.addOption({"tcp", "TCP serial bridge of the robot.", "host:port"});
    parser.addOption(
        {"simulate", "The built-in simulated robot, as fast as possible in lock-step."});
    parser.addOption({"realtime", "With --simulate: pace the simulator like the real robot."});
    parser.addOption(
        {"seed", "With --simulate: seed of the sensor and servo noise (default 1).", "n"});
    parser.addOption(
        {"push", "With --simulate: a push at the torso, IMPULSE_Ns[@T] or FORCE_N:DURATION_s[@T].",
         "push"});
    parser.addOption({"slope", "With --simulate: ground slope DEG[@T].", "slope"});
    parser.addOption({"noise", "With --simulate: added sensor noise SIGMA_N[@T].", "noise"});
    parser.addOption({"drop-link", "With --simulate: drop the link MS[@T].", "drop"});
    parser.addOption({"steps", "Steps to walk (default 4).", "n"});
    parser.addOption({"model", "SVR model (libsvm format) for --controller svr.", "file"});
    parser.addOption({"scaling", "svm-scale -s file of the model's features.", "file"});
    parser.addOption({"robot", "Robot description (default: the paper's robot).", "file.json"});
    parser.addOption({"record", "Record the session into this SQLite file.", "file.db"});
    parser.addOption(
        {"timeout", "Give up after this many seconds of wall time (default 300).", "s"});
    parser.addOption({"connect-timeout",
                      "Give up when no robot answered within this many seconds (default 10).",
                      "s"});
    parser.addOption({"loop-priority",
                      "Real-time (SCHED_FIFO) priority of the balance loop's thread, 1-99, or 0 "
                      "for normal scheduling (default 20; refused without CAP_SYS_NICE or "
                      "'ulimit -r', then normal).",
                      "n"});
    parser.addOption({"watchdog-ms",
                      "Link loss after this long without a valid sensor frame (default: 3 of "
                      "the robot's periods, 30 ms at 100 Hz).",
                      "ms"});
    addGaitOptions(parser);
    parser.addOption({"json", "The summary as one JSON object."});
    parser.addOption(keyOption());
    addParameterOptions(parser, *model);
    parser.allowRepeated({"push", "slope", "noise", "drop-link"}); // events, each at its time
    parser.addExclusive({"port", "tcp", "simulate"});
    refuseConstantHWithLaw(parser);
    if (!parser.parse(renameConstantH(arguments))) {
        return Ok;
    }
    const app::ConnectionTarget target = targetFrom(parser);
    const int steps = static_cast<int>(parser.integer("steps", 4, 1, 10000));
    const double timeout_s = parser.number("timeout", 300, 1, 86400);
    const double connectTimeout_s = parser.number("connect-timeout", 10, 0.1, 3600);
    const int loopPriority = static_cast<int>(parser.integer("loop-priority", 20, 0, 99));
    link::LinkSettings linkSettings;
    linkSettings.key = target.key;
    if (parser.isSet("watchdog-ms")) {
        linkSettings.watchdogTimeout = std::chrono::microseconds(
            std::llround(parser.number("watchdog-ms", 30, 1, 60000) * 1000));
    }
    const loop::ParameterSet parameters = parametersFrom(parser, model);

    const robot::RobotDescription robot = robotFrom(parser);

    // The gait, checked against this walk's step length before anything connects.
    const double stepLength = parameters.value(loop::param::kStepLength);
    const loop::GaitFile gaitFile = gaitFrom(parser, robot, {&stepLength, 1});

    std::shared_ptr<control::SvrController> svr;
    if (parameters.choice(loop::param::kController) == "svr") {
        svr = svrFrom(parser);
    }

    session::Recorder recorder;
    std::unique_ptr<loop::RecorderSink> sink;
    if (parser.isSet("record")) {
        session::SessionMetadata metadata = loop::WalkRecording::metadata(
            robot, parameters, target.describe().toStdString(), gaitFile);
        metadata.values["steps"] = std::to_string(steps);
        try {
            recorder.open(parser.value("record").toStdString(), metadata);
        } catch (const std::exception& e) {
            throw IoFailure(std::string("--record: ") + e.what());
        }
        sink = std::make_unique<loop::RecorderSink>(recorder);
    }

    auto exchange = std::make_shared<loop::ParameterExchange>(parameters);
    loop::WalkRunSettings settings;
    settings.steps = steps;
    settings.connectTimeout = std::chrono::milliseconds(std::llround(connectTimeout_s * 1000));
    settings.timeout = std::chrono::milliseconds(std::llround(timeout_s * 1000));
    settings.letGoWhenDone = true; // the robot holds in the period the walk ends
    std::optional<loop::WalkResult> result;
    std::string ended; // into the recording's summary
    std::string scheduling;
    {
        loop::LoopThread thread(robot, exchange, loopPriority);
        scheduling = thread.scheduling().description;
        thread.setTransport([&] { return app::makeTransport(target, robot); }, linkSettings);
        thread.invokeAndWait([&](loop::BalanceLoop& l) {
            l.setSink(sink.get());
            l.setSvr(svr);
            if (gaitFile.cycle) {
                l.setGait(gaitFile); // checked above; its event goes into the recording
            }
        });
        loop::WalkRun run(thread, settings); // it drains the loop's ring itself
        app::TerminationSignals terminate;
        QObject::connect(&terminate, &app::TerminationSignals::received, &run,
                         [&run](int, const QString& name) { run.interrupt(name); });
        QObject::connect(&run, &loop::WalkRun::finished, QCoreApplication::instance(),
                         &QCoreApplication::quit);
        run.start();
        if (!run.isFinished()) {
            QCoreApplication::exec();
        }
        thread.invokeAndWait([](loop::BalanceLoop& l) { l.setSink(nullptr); });
        result = run.result();
        ended = loop::WalkRecording::ending(&run);
    }
    const loop::WalkResult& report = *result;
    const bool recorded = recorder.isOpen();
    const bool recordOk = recorder.close(ended);

    const QJsonObject summary = report.toJson(QJsonObject{
        {"reference", QString::fromStdString(parameters.choice(loop::param::kReference))},
        {"controller", QString::fromStdString(parameters.choice(loop::param::kController))},
        {"gait",
         gaitFile.cycle ? QString::fromStdString(gaitFile.path) : QStringLiteral("designed")},
        {"gait_kind", gaitFile.human   ? QStringLiteral("human")
                      : gaitFile.cycle ? QStringLiteral("recorded")
                                       : QStringLiteral("designed")},
        {"recorded", recorded ? QJsonValue(recordOk) : QJsonValue()},
        {"loop_scheduling", QString::fromStdString(scheduling)},
    });
    if (parser.isSet("json")) {
        std::printf("%s\n", QJsonDocument(summary).toJson(QJsonDocument::Compact).constData());
    } else {
        std::fputs(qPrintable(report.toText()), stdout);
        std::printf("loop         %s\n", scheduling.c_str());
    }
    if (recorded && !recordOk) {
        std::fprintf(stderr, "zmpctl walk: recording failed: %s\n", recorder.errorString().c_str());
        return IoError;
    }
    return report.status();
}

} // namespace zmp::cli
