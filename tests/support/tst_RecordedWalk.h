#pragma once
// A walk of the real MuJoCo simulator in lock-step, recorded by the live loop into a session file
// (BalanceLoop -> RecorderSink -> Recorder), with the edits an operator makes: a K_d change that
// walk() takes with it between frames, α and K_p changed when step 1 begins, the operator's stop.
// The recordings the re-run's tests re-run.
#include "control/SvrController.h"
#include "loop/BalanceLoop.h"
#include "loop/BalanceParameters.h"
#include "loop/RecorderSink.h"
#include "robot/DescriptionLoader.h"
#include "session/Recorder.h"
#include "sim/SimTransport.h"
#include "tst_Patience.h"

#include <QString>
#include <QTest>

#include <functional>
#include <memory>

namespace zmp::test {

/// How a recorded walk is driven.
struct WalkScript {
    const char* reference = "proposed";
    const char* controller = "pd";
    int steps = 3;            ///< 0: until the operator's stop
    bool stopAtStep1 = false; ///< the operator stops once step 1 begins
    bool editMidWalk = true;  ///< α (next step) and K_p (at once) changed when step 1 begins
};

/// Records a walk of the simulated robot (lock-step) as the live loop does, through its
/// RecorderSink into a session file; "" or what went wrong.
inline QString recordSimulatedWalk(const QString& path, const WalkScript& script,
                                   std::shared_ptr<control::SvrController> svr) {
    auto parameters = loop::ParameterSet::defaults(loop::makeBalanceParameterModel())
                          .withChoice(loop::param::kReference, script.reference)
                          .withChoice(loop::param::kController, script.controller)
                          .with(loop::param::kStepLength, 0.07)
                          .with(loop::param::kSwingTime, 2.0);
    auto exchange = std::make_shared<loop::ParameterExchange>(parameters);
    loop::BalanceLoop balance(robot::paperRobot(), exchange);
    balance.setTransport(std::make_unique<sim::SimTransport>(
        robot::paperRobot(), sim::SimulatorConfig{}, sim::SimTransport::Pacing::LockStep));
    session::Recorder recorder;
    session::SessionMetadata metadata;
    metadata.values["gait"] = "designed";
    recorder.open(path.toStdString(), metadata);
    loop::RecorderSink sink(recorder);
    balance.setSink(&sink);
    balance.setSvr(std::move(svr));
    bool ended = false;
    QString outcome;
    QObject::connect(&balance, &loop::BalanceLoop::walkEnded,
                     [&](loop::WalkOutcome o, const QString&) {
                         ended = true;
                         outcome = QString::fromLatin1(loop::machineName(o));
                     });
    int standingSamples = 0;
    bool edited = false;
    const auto drain = [&] {
        balance.ring().drain([&](const session::LoopSample& s) {
            if (s.state == session::LoopState::Standing)
                ++standingSamples;
            if (s.state == session::LoopState::Walking && s.step == 1 && !edited) {
                edited = true;
                if (script.editMidWalk) {
                    const auto latest = exchange->latest();
                    exchange->publish(
                        latest->with(loop::param::kAlpha, 0.8)
                            .with(loop::param::kKp, latest->value(loop::param::kKp) * 1.5)
                            .with(loop::param::kKc, latest->value(loop::param::kKc) * 1.5));
                }
                if (script.stopAtStep1)
                    balance.stop();
            }
        });
    };
    const auto waitFor = [&](const std::function<bool()>& done) {
        return QTest::qWaitFor(
            [&] {
                drain();
                return done();
            },
            kPatienceMs);
    };
    balance.connectLink();
    if (!waitFor([&] { return balance.state() == session::LoopState::Connected; }))
        return QStringLiteral("no connection");
    balance.stand();
    // Standing settled (the 1.5 s ramp): a K_d (K_v) edit that walk() takes with it, between
    // frames, as a walk asked for right after an Apply does.
    if (!waitFor([&] { return standingSamples > 200; }))
        return QStringLiteral("did not stand");
    const auto latest = exchange->latest();
    exchange->publish(latest->with(loop::param::kKd, latest->value(loop::param::kKd) * 1.25)
                          .with(loop::param::kKv, latest->value(loop::param::kKv) * 1.25));
    balance.walk(script.steps);
    if (!waitFor([&] { return ended; }))
        return QStringLiteral("the walk did not end");
    drain();
    balance.setSink(nullptr);
    if (!recorder.close(outcome.toStdString()))
        return QStringLiteral("recording failed");
    if (outcome != QLatin1String("walked")) // a walk until stopped is walked too
        return QStringLiteral("the walk ended ") + outcome;
    return {};
}

/// A walk of `steps` steps with the PD teacher and no edit, recorded at `path`; "" or what went
/// wrong.
inline QString recordPlainWalk(const QString& path, int steps) {
    WalkScript script;
    script.steps = steps;
    script.editMidWalk = false;
    return recordSimulatedWalk(path, script, nullptr);
}

} // namespace zmp::test
