#pragma once
// zmpctl walk's options that say where the robot is and which parameters to walk with.

#include "CliOptions.h"
#include "ConnectionTarget.h"

#include "loop/ParameterSet.h"
#include "robot/RobotDescription.h"

#include <memory>

namespace zmp::control {
class SvrController;
}

namespace zmp::cli {

/// One option per tunable parameter, with its range, unit and default in the help.
void addParameterOptions(CliParser& parser, const loop::ParameterModel& model);
/// The parameter set the options ask for (UsageError naming the option when refused).
loop::ParameterSet parametersFrom(const CliParser& parser,
                                  std::shared_ptr<const loop::ParameterModel> model);
/// The SVR controller of --model (and --scaling), or the default model in resources/control
/// without --model: UsageError when there is none or it is refused, IoFailure when it cannot be
/// read.
std::shared_ptr<control::SvrController> svrFrom(const CliParser& parser);
/// The robot description of --robot FILE, else the paper's robot (IoFailure when the file
/// cannot be read, UsageError when it is refused).
robot::RobotDescription robotFrom(const CliParser& parser);
/// Exactly one of --port, --tcp, --simulate, with the simulator's disturbances and the link's
/// --key (UsageError; IoFailure for a key file that cannot be read).
app::ConnectionTarget targetFrom(const CliParser& parser);

} // namespace zmp::cli
