#include "TwinWalk.h"

#include "CancelToken.h"
#include "ExperimentError.h"

#include "control/SvrController.h"
#include "loop/BalanceParameters.h"
#include "loop/LoopThread.h"
#include "loop/RecorderSink.h"
#include "loop/WalkRun.h"
#include "session/Recorder.h"
#include "sim/SimTransport.h"

#include <QEventLoop>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace zmp::experiment {

TwinWalk walkOnTwin(const TwinWalkSpec& spec, CancelToken& cancel) {
    const robot::RobotDescription& robot = *spec.robot;
    if (std::filesystem::exists(spec.recordPath)) {
        // Never written over: an earlier experiment's sessions are kept.
        throw ExperimentIoError("experiment: " + spec.recordPath + " exists already");
    }
    session::Recorder recorder;
    session::SessionMetadata metadata;
    metadata.robotId = robot.name;
    metadata.values[session::metadata_key::kSensorX_m] = std::to_string(robot.normalisation.xZmpM);
    metadata.values["parameters"] = spec.parameters.toJson();
    metadata.values["target"] = "simulated robot (lock-step)";
    metadata.values["steps"] = std::to_string(spec.steps);
    metadata.values["seed"] = std::to_string(spec.seed);
    metadata.values["experiment"] = spec.experiment;
    metadata.values["gait"] = spec.gait.cycle
                                  ? (spec.gait.human ? "human: " : "") + spec.gait.label()
                                  : std::string("designed");
    try {
        recorder.open(spec.recordPath, metadata);
    } catch (const std::exception& e) {
        throw ExperimentIoError("experiment: " + spec.recordPath + ": " + e.what());
    }
    loop::RecorderSink sink(recorder);

    auto exchange = std::make_shared<loop::ParameterExchange>(spec.parameters);
    loop::WalkRunSettings settings;
    settings.steps = spec.steps;
    settings.connectTimeout = std::chrono::seconds(10);
    settings.letGoWhenDone = true; // the robot holds in the period the walk ends
    // Lock-step walks take a fraction of their simulated time; a generous bound for a loaded
    // machine (a walk of N steps of T0 each, ten times over, at least a minute).
    const double stepTime = spec.parameters.value(loop::param::kSwingTime) * 1.2 + 1;
    settings.timeout = std::chrono::milliseconds(
        static_cast<long long>(std::max(60.0, 10 * stepTime * (spec.steps + 2)) * 1000));

    TwinWalk walk;
    {
        loop::LoopThread thread(robot, exchange, 0);
        const std::uint64_t seed = spec.seed;
        thread.setTransport([&robot, seed] {
            sim::SimulatorConfig config;
            config.robot.seed = seed; // the same seed, the same walk
            // Lock-step: as fast as the machine allows, the same walk on any machine.
            return std::make_unique<sim::SimTransport>(robot, config,
                                                       sim::SimTransport::Pacing::LockStep);
        });
        thread.invokeAndWait([&](loop::BalanceLoop& l) {
            l.setSink(&sink);
            l.setSvr(spec.svr);
            if (spec.gait.cycle) {
                l.setGait(spec.gait); // checked by the caller; its event goes into the recording
            }
        });
        loop::WalkRun run(thread, settings); // it drains the loop's ring itself
        QEventLoop events;
        // Heard on this thread (queued from the one that asks).
        const auto interrupt = QObject::connect(&cancel, &CancelToken::requested, &run,
                                                [&run](const QString& why) { run.interrupt(why); });
        QObject::connect(&run, &loop::WalkRun::finished, &events, &QEventLoop::quit);
        run.start();
        if (cancel.isRequested()) {
            run.interrupt(QStringLiteral("cancelled")); // asked before the connection was made
        }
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

} // namespace zmp::experiment
