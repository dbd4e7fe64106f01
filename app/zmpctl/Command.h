#pragma once

#include "CliOptions.h"

#include <QString>
#include <QStringList>

#include <span>

namespace zmp::cli {

/// One subcommand. `run` gets the arguments from the subcommand's name on
/// ("zmpctl reference --kind kurt" gives {"reference", "--kind", "kurt"}).
struct Command {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& arguments);
};

/// Every subcommand, in the order `zmpctl --help` lists them.
std::span<const Command> commands();

} // namespace zmp::cli
