#pragma once

#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"
#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/PerformanceIndexes.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace zmp::control {
class SvrController;
}
namespace zmp::session {
class SessionReader;
}

namespace zmp::loop {

/// A recording that cannot be re-run, or parameters the re-run refuses; the message says why.
class RerunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// What a re-run changes. Each parameter named here is fixed to its value for the whole walk
/// (in every parameter set the recording holds); the others follow the recording, changes made
/// mid-walk included, at the sample they took effect. Empty: the walk as recorded.
struct RerunSettings {
    std::map<std::string, double> values;       ///< numbers by parameter name (SI)
    std::map<std::string, std::string> choices; ///< choices by name: reference, controller, ...
    /// The SVR the "svr" controller runs (as the loop: none loaded, it runs without control).
    std::shared_ptr<control::SvrController> svr;
};

/// One period of the re-run: the recorded sample and what the fresh pipeline made of the same
/// sensor frame. The loop's own fields (period, state, parameter version, latency) are the
/// recording's: the re-run is open loop, the robot's motion is the recorded one.
struct RerunSample {
    const session::LoopSample& recorded;
    const session::LoopSample& rerun;
};

/// The re-run's outcome: the two walks' indexes (eqs. 12-13) over the same samples, what the
/// re-run configured, and how far it reproduced the recording.
struct RerunResult {
    std::uint64_t samples = 0;
    /// Samples whose correction and joint commands are bit for bit the recorded ones.
    std::uint64_t identicalSamples = 0;
    session::WalkIndexes recorded;
    session::WalkIndexes rerun;
    double sensorX_m = session::kPaperSensorX_m;
    double period_s = 0;
    /// Where the control period came from: the robot's HELLO as the recording says it, or the
    /// robot's clock (older recordings).
    std::string periodSource;
    /// The parameter sets the re-run was configured with (the overrides in them), by the period
    /// from which each is in force: what a recording of the re-run keeps.
    std::vector<session::ParameterSetRecord> parameterSets;
    /// What the user should know (the recording began after the connection, ...).
    std::vector<std::string> warnings;
    bool cancelled = false;
};

/// The what-if re-run (issue 14): a recorded walk's raw sensor frames, as received, through a
/// fresh BalancePipeline with other parameters, driven as the live loop drove its own (the same
/// calls at the same samples: connection, standing, walk start, stop, the parameter sets in
/// force), giving the samples, corrections and commands that pipeline would have produced.
/// Open loop: the recorded robot did not feel these commands, so the measured ZMP and angles
/// are the recording's. With no settings it reproduces the recording bit for bit.
class WhatIfRun {
public:
    /// Called for each period, in order; return false to stop (RerunResult::cancelled).
    using SampleSink = std::function<bool(const RerunSample&)>;

    /// Throws RerunError when the recording cannot be re-run (schema 1, a gait from a file, a
    /// walk already under way when the recording began) or `settings` are refused (an unknown
    /// parameter, a value outside its range, a combination the pipeline refuses).
    WhatIfRun(session::SessionReader& reader, const robot::RobotDescription& description,
              RerunSettings settings);
    ~WhatIfRun();

    /// Runs the whole recording; SessionError when the file fails to read.
    RerunResult run(const SampleSink& sink = {});

    /// The parameters in force at the recording's start, with the settings applied (JSON).
    std::string initialParameters() const;
    /// Whether any parameter set of the re-run (the settings applied) has the SVR controller.
    bool usesSvr() const;
    /// The SVR the "svr" controller runs (replaces the settings' one).
    void setSvr(std::shared_ptr<control::SvrController> svr) { settings_.svr = std::move(svr); }

private:
    /// The values of a recorded set (JSON) with the settings applied; RerunError when refused.
    std::vector<double> overridden(const std::string& json) const;
    std::string initialParametersRecorded() const;

    session::SessionReader& reader_;
    robot::RobotDescription description_;
    RerunSettings settings_;
    std::shared_ptr<const ParameterModel> model_;
};

} // namespace zmp::loop
