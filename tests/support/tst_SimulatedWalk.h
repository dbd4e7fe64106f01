#pragma once
// A walk of the real MuJoCo simulator in lock-step through the whole protocol path, on the
// calling thread's event loop, for tests and benchmarks that need the samples a real walk gives
// (the plots' scales, their cost): connect, stand, walk N steps with the paper's parameters,
// every loop sample taken from the loop's ring as it comes (the console's data path).
#include "loop/BalanceLoop.h"
#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"
#include "sim/SimTransport.h"

#include <QCoreApplication>
#include <QDeadlineTimer>

#include <functional>
#include <memory>
#include <vector>

namespace zmp::test {

struct SimulatedWalk {
    bool walked = false; ///< the walk ended as "walked"
    std::vector<session::LoopSample> samples;
};

/// Walks `steps` steps of `reference` (0.07 m, 2 s swing, PD) and returns every sample from the
/// connection on; `onSample` sees each as it is drained. Gives up after `timeout_ms` of wall
/// time (lock-step runs at the machine's pace).
inline SimulatedWalk
walkSimulatedRobot(int steps, const char* reference = "proposed", int timeout_ms = 120000,
                   const std::function<void(const session::LoopSample&)>& onSample = {}) {
    auto parameters = loop::ParameterSet::defaults(loop::makeBalanceParameterModel())
                          .withChoice(loop::param::kReference, reference)
                          .withChoice(loop::param::kController, "pd")
                          .with(loop::param::kStepLength, 0.07)
                          .with(loop::param::kSwingTime, 2.0);
    auto exchange = std::make_shared<loop::ParameterExchange>(std::move(parameters));
    loop::BalanceLoop balance(robot::paperRobot(), exchange);
    balance.setTransport(std::make_unique<sim::SimTransport>(
        robot::paperRobot(), sim::SimulatorConfig{}, sim::SimTransport::Pacing::LockStep));
    SimulatedWalk walk;
    bool ended = false;
    QObject::connect(&balance, &loop::BalanceLoop::walkEnded, [&](loop::WalkOutcome outcome) {
        ended = true;
        walk.walked = outcome == loop::WalkOutcome::Walked;
    });
    const auto drain = [&] {
        balance.ring().drain([&](const session::LoopSample& s) {
            walk.samples.push_back(s);
            if (onSample)
                onSample(s);
        });
    };
    const auto runUntil = [&](const std::function<bool()>& done) {
        QDeadlineTimer deadline(timeout_ms);
        while (!done() && !deadline.hasExpired()) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
            drain();
        }
        return done();
    };
    balance.connectLink();
    if (!runUntil([&] { return balance.state() == session::LoopState::Connected; }))
        return walk;
    balance.stand();
    balance.walk(steps);
    runUntil([&] { return ended; });
    drain();
    return walk;
}

} // namespace zmp::test
