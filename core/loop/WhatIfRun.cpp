#include "loop/WhatIfRun.h"

#include "control/SvrController.h"
#include "loop/ActiveParameters.h"
#include "loop/BalanceLoop.h"
#include "loop/BalanceParameters.h"
#include "loop/BalancePipeline.h"
#include "loop/LoopStateMachine.h"
#include "session/SessionReader.h"
#include "session/StoredValue.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <set>

namespace zmp::loop {

namespace {

using session::LoopSample;
using session::LoopState;

// The event BalanceLoop::onEstablished records: "control period N us, from the robot's HELLO".
constexpr std::string_view kHelloPeriod = "control period ";

std::optional<long long> helloPeriodUs(const session::SessionEvent& e) {
    if (e.kind != session::SessionEvent::Kind::Link || !e.text.starts_with(kHelloPeriod)) {
        return std::nullopt;
    }
    const char* begin = e.text.data() + kHelloPeriod.size();
    const char* end = e.text.data() + e.text.size();
    long long us = 0;
    const auto [rest, ec] = std::from_chars(begin, end, us);
    if (ec != std::errc() || us <= 0 || std::string_view(rest, end - rest).substr(0, 3) != " us") {
        return std::nullopt;
    }
    return us;
}

bool walkingState(LoopState s) {
    return s == LoopState::Walking || s == LoopState::Stopping;
}

/// The correction and every joint command, bit for bit as the recording keeps them.
bool sameOutput(const LoopSample& a, const LoopSample& b) {
    if (!session::sameAsStored(a.correction_rad, b.correction_rad) ||
        !session::sameAsStored(a.torsoCorrection_rad, b.torsoCorrection_rad) ||
        !session::sameAsStored(a.ankleCorrection_rad, b.ankleCorrection_rad)) {
        return false;
    }
    for (std::size_t j = 0; j < a.jointCommand_rad.size(); ++j) {
        if (!session::sameAsStored(a.jointCommand_rad[j], b.jointCommand_rad[j])) {
            return false;
        }
    }
    return true;
}

/// Stops forEachSample when the sink asks to.
struct Cancelled {};

} // namespace

WhatIfRun::WhatIfRun(session::SessionReader& reader, const robot::RobotDescription& description,
                     RerunSettings settings)
    : reader_(reader)
    , description_(description)
    , settings_(std::move(settings))
    , model_(makeBalanceParameterModel()) {
    if (!reader_.canRerun()) {
        throw RerunError(reader_.path() + ": " + reader_.limitations());
    }
    const auto& meta = reader_.metadata().values;
    if (const auto gait = meta.find("gait"); gait != meta.end() && gait->second != "designed") {
        throw RerunError(reader_.path() + ": the walk used the gait '" + gait->second +
                         "'; a re-run walks the designed gait only");
    }
    for (const auto& e : reader_.events()) {
        if (e.kind == session::SessionEvent::Kind::Parameter &&
            (e.text.starts_with("gait: recorded") || e.text.starts_with("gait: human"))) {
            throw RerunError(reader_.path() + ": the walk used a gait from a file (" + e.text +
                             "); a re-run walks the designed gait only");
        }
    }
    for (const auto& [name, value] : settings_.values) {
        const auto index = model_->find(name);
        if (!index || model_->specs()[*index].isChoice()) {
            throw RerunError("'" + name + "' is not a numeric parameter");
        }
        try {
            model_->check(*index, value);
        } catch (const ParameterError& e) {
            throw RerunError(e.what());
        }
    }
    for (const auto& [name, choice] : settings_.choices) {
        const auto index = model_->find(name);
        if (!index || !model_->specs()[*index].isChoice()) {
            throw RerunError("'" + name + "' is not a choice parameter");
        }
        const auto& choices = model_->specs()[*index].choices;
        if (std::find(choices.begin(), choices.end(), choice) == choices.end()) {
            throw RerunError(name + " '" + choice + "' is not one of its choices");
        }
    }
    if (reader_.parameterSets().empty()) {
        throw RerunError(reader_.path() + ": no parameter set is recorded: nothing to configure "
                                          "a re-run with");
    }
    // A combination the pipeline refuses is refused now, before anything runs.
    BalancePipeline probe(description_, BalanceLoop::kPeriodBeforeHello_s);
    try {
        probe.configure(ActiveParameters(std::make_shared<const ParameterSet>(
            ParameterSet::defaults(model_).withValues(overridden(initialParametersRecorded())))));
    } catch (const RerunError&) {
        throw;
    } catch (const std::exception& e) {
        throw RerunError(std::string("the re-run's parameters are refused: ") + e.what());
    }
}

WhatIfRun::~WhatIfRun() = default;

std::string WhatIfRun::initialParametersRecorded() const {
    return reader_.parameterSets().front().parameters;
}

std::string WhatIfRun::initialParameters() const {
    return parametersJson(*model_, overridden(initialParametersRecorded()));
}

bool WhatIfRun::usesSvr() const {
    const std::size_t controller = model_->indexOf(param::kController);
    for (const auto& set : reader_.parameterSets()) {
        const std::vector<double> values = overridden(set.parameters);
        if (model_->specs()[controller].choices.at(static_cast<std::size_t>(values[controller])) ==
            "svr") {
            return true;
        }
    }
    return false;
}

std::vector<double> WhatIfRun::overridden(const std::string& json) const {
    std::vector<double> values;
    try {
        values = parametersFromJson(*model_, json);
    } catch (const ParameterError& e) {
        throw RerunError(reader_.path() + ": a recorded parameter set is refused: " + e.what());
    }
    for (const auto& [name, value] : settings_.values) {
        values[model_->indexOf(name)] = value;
    }
    for (const auto& [name, choice] : settings_.choices) {
        const std::size_t i = model_->indexOf(name);
        const auto& choices = model_->specs()[i].choices;
        values[i] = static_cast<double>(std::find(choices.begin(), choices.end(), choice) -
                                        choices.begin());
    }
    return values;
}

RerunResult WhatIfRun::run(const SampleSink& sink) {
    RerunResult result;
    if (const auto xs = session::recordedSensorX(reader_.metadata())) {
        result.sensorX_m = *xs;
    } else {
        throw RerunError(reader_.path() + ": its sensor_x_m is not a positive length");
    }

    // What the loop recorded of its own decisions: the robot's period at each connection, and
    // the periods in which a walk of N steps began its last step by itself.
    std::vector<std::pair<std::uint64_t, long long>> periods; // (event period, us)
    std::set<std::uint64_t> lastStepBegan;
    const std::string lastStep = std::string(toString(LoopState::Walking)) + " -> " +
                                 toString(LoopState::Stopping) + ": " + BalanceLoop::kLastStepBegan;
    for (const auto& e : reader_.events()) {
        if (const auto us = helloPeriodUs(e)) {
            periods.emplace_back(e.period, *us);
        } else if (e.kind == session::SessionEvent::Kind::State && e.text == lastStep) {
            lastStepBegan.insert(e.period);
        }
    }
    const std::vector<session::ParameterSetRecord> sets = reader_.parameterSets();

    session::PerformanceAccumulator recordedIndexes(result.sensorX_m);
    session::PerformanceAccumulator rerunIndexes(result.sensorX_m);
    BalancePipeline pipeline(description_, BalanceLoop::kPeriodBeforeHello_s);
    std::vector<double> current;
    const auto configure = [&](const session::ParameterSetRecord& set) {
        current = overridden(set.parameters);
        try {
            pipeline.configure(ActiveParameters(std::make_shared<const ParameterSet>(
                ParameterSet::defaults(model_).withValues(current))));
        } catch (const std::exception& e) {
            throw RerunError("the parameters in force from period " + std::to_string(set.period) +
                             " are refused: " + e.what());
        }
        session::ParameterSetRecord applied = set;
        applied.parameters = parametersJson(*model_, current);
        result.parameterSets.push_back(std::move(applied));
    };
    // As the loop: made for the placeholder period and configured with the values in force
    // when the recording started, then the SVR.
    configure(sets.front());
    pipeline.setSvr(settings_.svr);
    std::size_t nextSet = 1;

    // The robot's period for a connection whose first sample is `period`: its HELLO's as the
    // loop recorded it. A HELLO that named none left the loop on its placeholder, and so is the
    // re-run.
    const auto periodAt = [&](std::uint64_t period) -> std::optional<double> {
        std::optional<long long> us;
        for (const auto& [at, value] : periods) {
            if (at <= period) {
                us = value;
            }
        }
        if (!us) {
            return std::nullopt;
        }
        return static_cast<double>(*us) * 1e-6; // as BalanceLoop::onEstablished
    };

    std::optional<LoopSample> previous;
    robot::JointAngles lastMeasured = description_.homePosture();
    const auto each = [&](const LoopSample& s) {
        const bool first = !previous;
        if (first) {
            if (walkingState(s.state)) {
                throw RerunError(reader_.path() +
                                 ": the recording begins in the middle of a walk: the walk's "
                                 "start is not recorded, so it cannot be re-run");
            }
            if (s.period != 1) { // the loop's first period is 1
                result.warnings.push_back(
                    "the recording began at the loop's period " + std::to_string(s.period) + " (" +
                    toString(s.state) +
                    "), not at its first: the re-run's filters start at its first sample, so "
                    "its first periods may differ from the recording");
            }
        }
        // A connection (the loop's onEstablished; closeLink's reset before it): the robot's
        // period, then the values in force again.
        if (first || (s.state == LoopState::Connected && previous->state != LoopState::Connected)) {
            if (!first) {
                pipeline.reset();
            }
            if (const auto period_s = periodAt(s.period)) {
                pipeline.setPeriod(*period_s);
                result.periodSource = "the robot's HELLO";
            } else {
                result.periodSource = "the loop's placeholder: no period from the robot's HELLO "
                                      "is recorded";
            }
            pipeline.configure(ActiveParameters(std::make_shared<const ParameterSet>(
                ParameterSet::defaults(model_).withValues(current))));
            result.period_s = pipeline.periodS();
        }
        // The parameter sets in force from this period on, in the order they were applied.
        while (nextSet < sets.size() && sets[nextSet].period <= s.period) {
            configure(sets[nextSet++]);
        }
        // The operator's commands between frames, as the states show them. Asked to stand
        // before the first frame, the loop stood up from its start values: time 0, home.
        if (first && s.state == LoopState::Standing) {
            pipeline.beginStanding(s.period == 1 ? 0.0 : s.robotTime_s, lastMeasured);
        }
        if (previous) {
            const LoopState before = previous->state;
            if (s.state == LoopState::Standing &&
                (before == LoopState::Connected || before == LoopState::Holding)) {
                if (before == LoopState::Holding) {
                    pipeline.reset(); // resume()
                }
                pipeline.beginStanding(previous->robotTime_s, lastMeasured);
            }
            if (s.state == LoopState::Walking && before == LoopState::Standing) {
                pipeline.startWalk(previous->robotTime_s, lastStepBegan.contains(s.period) ? 1 : 0);
            } else if (s.state == LoopState::Walking && lastStepBegan.contains(s.period)) {
                pipeline.stopWalk(); // a walk of N steps: step N - 1 begins in this period
            }
            if (s.state == LoopState::Stopping && before == LoopState::Walking) {
                pipeline.stopWalk(); // the operator's stop (no effect once the last step began)
            }
        }
        // The sample that closes a walk is recorded standing, but it was walked.
        const bool walking = walkingState(s.state) || (s.state == LoopState::Standing && previous &&
                                                       walkingState(previous->state));

        PeriodInput in;
        in.forceCounts = s.forceCounts;
        if (s.servoReported) {
            robot::JointAngles q;
            std::copy(s.jointMeasured_rad.begin(), s.jointMeasured_rad.end(), q.begin());
            in.servoPositions = q;
        }
        in.robotTime_s = s.robotTime_s;
        in.robotStatus = s.robotStatus;
        in.arrival_ns = s.arrival_ns;
        in.sensorSequence = s.sensorSequence;
        LoopSample out;
        robot::JointAngles command{};
        pipeline.step(in, walking, out, command);
        // The loop's own fields are the recording's: open loop.
        out.period = s.period;
        out.parameterVersion = s.parameterVersion;
        out.state = s.state;
        out.latency_s = s.latency_s;
        if (in.servoPositions) {
            lastMeasured = *in.servoPositions;
        }

        ++result.samples;
        if (sameOutput(s, out)) {
            ++result.identicalSamples;
        }
        recordedIndexes.add(s);
        rerunIndexes.add(out);
        previous = s;
        if (sink && !sink(RerunSample{s, out})) {
            throw Cancelled{};
        }
    };
    try {
        reader_.forEachSample(session::SampleRange::all(), each);
    } catch (const Cancelled&) {
        result.cancelled = true;
    }
    recordedIndexes.finish();
    rerunIndexes.finish();
    result.recorded = recordedIndexes.walk();
    result.rerun = rerunIndexes.walk();
    if (result.periodSource.empty()) {
        result.periodSource = "none (no samples)";
    }
    return result;
}

} // namespace zmp::loop
