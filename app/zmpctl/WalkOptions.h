#pragma once
// zmpctl walk's options that say where the robot is and which parameters to walk with.

#include "CliOptions.h"
#include "ConnectionTarget.h"

#include "loop/ParameterSet.h"

#include <memory>

namespace zmp::cli {

/// One option per tunable parameter, with its range, unit and default in the help.
void addParameterOptions(CliParser& parser, const loop::ParameterModel& model);
/// The parameter set the options ask for (UsageError naming the option when refused).
loop::ParameterSet parametersFrom(const CliParser& parser,
                                  std::shared_ptr<const loop::ParameterModel> model);
/// Exactly one of --port, --tcp, --simulate, with the simulator's disturbances and the link's
/// --key (UsageError; IoFailure for a key file that cannot be read).
app::ConnectionTarget targetFrom(const CliParser& parser);

} // namespace zmp::cli
