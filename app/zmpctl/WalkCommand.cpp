// zmpctl walk: connect, stand, walk N steps with a reference and a controller, and report how
// it went (docs/cli.md). The same loop, pipeline and link as the console, without a window.
#include "CliOptions.h"
#include "Command.h"
#include "ConnectionTarget.h"
#include "DefaultSvr.h"
#include "WalkReport.h"

#include "control/Errors.h"
#include "control/SvrController.h"
#include "core/Version.h"
#include "gait/RecordedGait.h"
#include "loop/BalanceParameters.h"
#include "loop/GaitFile.h"
#include "loop/LoopThread.h"
#include "loop/RecorderSink.h"
#include "robot/DescriptionLoader.h"
#include "session/Recorder.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace zmp::cli {

namespace {

QString optionName(const loop::ParameterSpec& spec) {
    return spec.name == "h" ? kConstantHOption : QString::fromStdString(spec.name);
}

void addParameterOptions(CliParser& parser, const loop::ParameterModel& model) {
    for (const auto& spec : model.specs()) {
        QString help = QString::fromStdString(spec.description);
        if (spec.isChoice()) {
            QStringList names;
            for (const auto& c : spec.choices)
                names << QString::fromStdString(c);
            help += QStringLiteral(" One of %1 (default %2).")
                        .arg(names.join(QStringLiteral(", ")),
                             names.at(static_cast<int>(spec.defaultValue)));
        } else {
            help += QStringLiteral(" [%1, %2] %3 (default %4).")
                        .arg(spec.min)
                        .arg(spec.max)
                        .arg(QString::fromStdString(spec.unit))
                        .arg(spec.defaultValue);
        }
        parser.addOption({optionName(spec), help, QStringLiteral("value")});
    }
}

loop::ParameterSet parametersFrom(const CliParser& parser,
                                  std::shared_ptr<const loop::ParameterModel> model) {
    auto set = loop::ParameterSet::defaults(model);
    try {
        for (const auto& spec : model->specs()) {
            const QString name = optionName(spec);
            if (!parser.isSet(name))
                continue;
            if (spec.isChoice()) {
                set = set.withChoice(spec.name, parser.value(name).toStdString());
            } else {
                set = set.with(spec.name, parser.number(name, spec.defaultValue, -1e300, 1e300));
            }
        }
        if (parser.isSet(kConstantHOption)) {
            set = set.withChoice(loop::param::kHMode, "constant");
        }
    } catch (const loop::ParameterError& e) {
        throw UsageError(std::string("--") + e.what());
    }
    return set;
}

app::ConnectionTarget targetFrom(const CliParser& parser) {
    const int given =
        int(parser.isSet("port")) + int(parser.isSet("tcp")) + int(parser.isSet("simulate"));
    if (given != 1) {
        throw UsageError(
            "say where the robot is: exactly one of --port DEV, --tcp HOST:PORT, --simulate");
    }
    app::ConnectionTarget t;
    if (parser.isSet("port")) {
        t.kind = app::ConnectionTarget::Kind::Serial;
        t.port = parser.value("port");
        t.baud = static_cast<qint32>(parser.integer("baud", 115200, 50, 4000000));
    } else if (parser.isSet("tcp")) {
        try {
            t = app::tcpTarget(parser.value("tcp"));
        } catch (const app::TargetError& e) {
            throw UsageError(std::string("--tcp: ") + e.what());
        }
    } else {
        t.kind = app::ConnectionTarget::Kind::Simulator;
        t.realTime = parser.isSet("realtime");
        t.seed = static_cast<std::uint64_t>(parser.integer("seed", 1, 0, 1LL << 53));
        try {
            for (const QString& p : parser.values("push"))
                t.disturbances.push_back(sim::parsePush(p.toStdString()));
            for (const QString& p : parser.values("slope"))
                t.disturbances.push_back(sim::parseSlope(p.toStdString()));
            for (const QString& p : parser.values("noise"))
                t.disturbances.push_back(sim::parseSensorNoise(p.toStdString()));
            for (const QString& p : parser.values("drop-link"))
                t.disturbances.push_back(sim::parseLinkDrop(p.toStdString()));
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
    }
    const bool disturbed = parser.isSet("push") || parser.isSet("slope") || parser.isSet("noise") ||
                           parser.isSet("drop-link");
    if (disturbed && t.kind != app::ConnectionTarget::Kind::Simulator) {
        throw UsageError("--push, --slope, --noise and --drop-link need --simulate");
    }
    return t;
}

} // namespace

int runWalk(const QStringList& arguments) {
    auto model = loop::makeBalanceParameterModel();
    CliParser parser(
        QStringLiteral("walk"),
        QStringLiteral("Stands the robot up, walks it and prints how it went. Exit codes: "
                       "0 walked, 3 fell, 4 link lost, 2 usage or bad input."));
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
    parser.addOption({"gait-file",
                      "Walk the gait cycle of this CSV file (docs/gait.md) instead of the "
                      "designed gait.",
                      "file.csv"});
    parser.addOption({"json", "The summary as one JSON object."});
    addParameterOptions(parser, *model);
    parser.allowRepeated({"push", "slope", "noise", "drop-link"}); // events, each at its time
    parser.addExclusive({"port", "tcp", "simulate"});
    parser.addExclusive({kConstantHOption, "h-slope", "h-intercept"});
    if (!parser.parse(renameConstantH(arguments))) {
        return Ok;
    }
    const app::ConnectionTarget target = targetFrom(parser);
    const int steps = static_cast<int>(parser.integer("steps", 4, 1, 10000));
    const double timeout_s = parser.number("timeout", 300, 1, 86400);
    const double connectTimeout_s = parser.number("connect-timeout", 10, 0.1, 3600);
    const int loopPriority = static_cast<int>(parser.integer("loop-priority", 20, 0, 99));
    link::LinkSettings linkSettings;
    if (parser.isSet("watchdog-ms")) {
        linkSettings.watchdogTimeout = std::chrono::microseconds(
            std::llround(parser.number("watchdog-ms", 30, 1, 60000) * 1000));
    }
    const loop::ParameterSet parameters = parametersFrom(parser, model);

    robot::RobotDescription robot;
    try {
        robot = parser.isSet("robot")
                    ? robot::loadRobotDescription(parser.value("robot").toStdString())
                    : robot::paperRobot();
    } catch (const robot::DescriptionFileError& e) {
        throw IoFailure(e.what());
    } catch (const std::exception& e) {
        throw UsageError(std::string("--robot: ") + e.what());
    }

    // The gait from file, checked against this walk's step length before anything connects.
    loop::GaitFile gaitFile;
    if (parser.isSet("gait-file")) {
        try {
            gaitFile = loop::loadGaitFile(parser.value("gait-file"));
            gait::RecordedGait(robot, gaitFile.cycle)
                .scaleFor(parameters.value(loop::param::kStepLength));
        } catch (const gait::GaitFileIoError& e) {
            throw IoFailure(e.what());
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--gait-file: ") + e.what());
        }
    }

    std::shared_ptr<control::SvrController> svr;
    if (parameters.choice(loop::param::kController) == "svr") {
        std::optional<std::filesystem::path> modelPath;
        if (parser.isSet("model")) {
            modelPath = parser.value("model").toStdString();
        } else {
            modelPath = app::defaultSvrModelPath();
        }
        if (!modelPath) {
            throw UsageError(
                "--controller svr needs --model FILE: no default model in resources/control "
                "(scripts/train-default-svr makes it)");
        }
        try {
            svr = app::loadSvrController(
                *modelPath, parser.isSet("scaling") ? std::optional<std::filesystem::path>(
                                                          parser.value("scaling").toStdString())
                                                    : std::nullopt);
        } catch (const control::FileError& e) {
            throw IoFailure(e.what());
        } catch (const std::exception& e) {
            throw UsageError(std::string("--model: ") + e.what());
        }
    }

    session::Recorder recorder;
    std::unique_ptr<loop::RecorderSink> sink;
    if (parser.isSet("record")) {
        session::SessionMetadata metadata;
        metadata.robotId = robot.name;
        metadata.values[session::metadata_key::kSensorX_m] =
            std::to_string(robot.normalisation.xZmpM);
        metadata.values["parameters"] = parameters.toJson();
        metadata.values["target"] = target.describe().toStdString();
        metadata.values["steps"] = std::to_string(steps);
        metadata.values["gait"] = gaitFile.cycle ? gaitFile.label() : std::string("designed");
        try {
            recorder.open(parser.value("record").toStdString(), metadata);
        } catch (const std::exception& e) {
            throw IoFailure(std::string("--record: ") + e.what());
        }
        sink = std::make_unique<loop::RecorderSink>(recorder);
    }

    auto exchange = std::make_shared<loop::ParameterExchange>(parameters);
    app::WalkReport report(steps);
    std::string scheduling;
    bool connected = false;
    {
        loop::LoopThread thread(robot, exchange, 0.01, loopPriority);
        scheduling = thread.scheduling().description;
        loop::BalanceLoop* balance = thread.loop();
        thread.setTransport([&] { return app::makeTransport(target, robot); }, linkSettings);
        thread.invokeAndWait([&](loop::BalanceLoop& l) {
            l.setSink(sink.get());
            l.setSvr(svr);
            if (gaitFile.cycle) {
                l.setGait(gaitFile); // checked above; its event goes into the recording
            }
        });
        QTimer drain;
        QObject::connect(&drain, &QTimer::timeout, [&] {
            balance->ring().drain([&](const session::LoopSample& s) { report.addSample(s); });
        });
        drain.start(10);
        QObject::connect(balance, &loop::BalanceLoop::stateChanged, &drain,
                         [&](session::LoopState, session::LoopState to, const QString&) {
                             if (to == session::LoopState::Connected) {
                                 connected = true;
                                 thread.invoke([steps](loop::BalanceLoop& l) {
                                     l.stand();
                                     l.walk(steps);
                                 });
                             }
                         });
        QObject::connect(balance, &loop::BalanceLoop::stepFinished, &drain,
                         [&](int step, double x, double n, qulonglong samples) {
                             report.addStep(step, x, n, samples);
                         });
        QObject::connect(balance, &loop::BalanceLoop::walkEnded, &drain, [&](const QString& how) {
            report.setEnded(how);
            // Let the metrics of the last step arrive (the next sample closes it), then stop.
            QTimer::singleShot(200, QCoreApplication::instance(), &QCoreApplication::quit);
        });
        QTimer::singleShot(static_cast<int>(timeout_s * 1000), QCoreApplication::instance(),
                           &QCoreApplication::quit);
        QTimer::singleShot(static_cast<int>(connectTimeout_s * 1000), &drain, [&] {
            if (!connected) {
                report.setEnded(QStringLiteral("no robot answered"));
                QCoreApplication::quit();
            }
        });
        thread.invoke([](loop::BalanceLoop& l) { l.connectLink(); });
        QCoreApplication::exec();
        thread.invokeAndWait([&](loop::BalanceLoop& l) {
            if (l.link())
                report.setLinkStatistics(l.link()->statistics());
            report.setRingDrops(l.ring().dropped());
            l.setSink(nullptr);
        });
        drain.stop();
        balance->ring().drain([&](const session::LoopSample& s) { report.addSample(s); });
    }
    const bool recorded = recorder.isOpen();
    const bool recordOk = recorder.close(report.ended().toStdString()); // into its summary

    const QJsonObject summary = report.toJson(QJsonObject{
        {"reference", QString::fromStdString(parameters.choice(loop::param::kReference))},
        {"controller", QString::fromStdString(parameters.choice(loop::param::kController))},
        {"gait",
         gaitFile.cycle ? QString::fromStdString(gaitFile.path) : QStringLiteral("designed")},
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
