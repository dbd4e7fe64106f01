#include "ExperimentWalk.h"

#include "CliOptions.h"
#include "ConnectionTarget.h"
#include "TerminationSignals.h"

#include "control/SvrController.h"
#include "loop/BalanceParameters.h"
#include "loop/LoopThread.h"
#include "loop/RecorderSink.h"
#include "loop/WalkRun.h"
#include "session/Recorder.h"

#include <QCoreApplication>
#include <QEventLoop>

#include <chrono>
#include <filesystem>

namespace zmp::cli {

ExperimentWalk runExperimentWalk(const ExperimentWalkSpec& spec,
                                 app::TerminationSignals& terminate) {
    const robot::RobotDescription& robot = *spec.robot;
    app::ConnectionTarget target;
    target.kind = app::ConnectionTarget::Kind::Simulator;
    target.realTime = false; // lock-step: as fast as the machine allows, the same walk
    target.seed = spec.seed;

    if (std::filesystem::exists(spec.recordPath)) {
        // Never written over: an earlier experiment's sessions are kept.
        throw IoFailure("experiment: " + spec.recordPath + " exists already");
    }
    session::Recorder recorder;
    session::SessionMetadata metadata;
    metadata.robotId = robot.name;
    metadata.values[session::metadata_key::kSensorX_m] = std::to_string(robot.normalisation.xZmpM);
    metadata.values["parameters"] = spec.parameters.toJson();
    metadata.values["target"] = target.describe().toStdString();
    metadata.values["steps"] = std::to_string(spec.steps);
    metadata.values["seed"] = std::to_string(spec.seed);
    metadata.values["experiment"] = spec.experiment;
    metadata.values["gait"] = spec.gait.cycle
                                  ? (spec.gait.human ? "human: " : "") + spec.gait.label()
                                  : std::string("designed");
    try {
        recorder.open(spec.recordPath, metadata);
    } catch (const std::exception& e) {
        throw IoFailure("experiment: " + spec.recordPath + ": " + e.what());
    }
    loop::RecorderSink sink(recorder);

    auto exchange = std::make_shared<loop::ParameterExchange>(spec.parameters);
    loop::WalkRunSettings settings;
    settings.steps = spec.steps;
    settings.connectTimeout = std::chrono::seconds(10);
    // Lock-step walks take a fraction of their simulated time; a generous bound for a loaded
    // machine (a walk of N steps of T0 each, ten times over, at least a minute).
    const double stepTime = spec.parameters.value(loop::param::kSwingTime) * 1.2 + 1;
    settings.timeout = std::chrono::milliseconds(
        static_cast<long long>(std::max(60.0, 10 * stepTime * (spec.steps + 2)) * 1000));

    ExperimentWalk walk;
    {
        loop::LoopThread thread(robot, exchange, 0);
        thread.setTransport([&] { return app::makeTransport(target, robot); });
        thread.invokeAndWait([&](loop::BalanceLoop& l) {
            l.setSink(&sink);
            l.setSvr(spec.svr);
            if (spec.gait.cycle) {
                l.setGait(spec.gait); // checked by the caller; its event goes into the recording
            }
        });
        loop::WalkRun run(thread, settings); // it drains the loop's ring itself
        QEventLoop events;
        const auto interrupt =
            QObject::connect(&terminate, &app::TerminationSignals::received, &run,
                             [&run](int, const QString& name) { run.interrupt(name); });
        QObject::connect(&run, &loop::WalkRun::finished, &events, &QEventLoop::quit);
        run.start();
        if (!run.isFinished()) {
            events.exec();
        }
        QObject::disconnect(interrupt);
        thread.invokeAndWait([](loop::BalanceLoop& l) { l.setSink(nullptr); });
        walk.result = run.result();
    }
    walk.recorded = recorder.close(loop::machineName(walk.result.ended().outcome));
    if (!walk.recorded) {
        walk.recordError = recorder.errorString();
    }
    return walk;
}

} // namespace zmp::cli
