#pragma once

#include <QString>
#include <QStringList>

#include <span>
#include <stdexcept>

namespace zmp::cli {

/// zmpctl's exit codes (docs/cli.md). Scripts rely on them: never renumber.
enum ExitCode : int {
    Ok = 0,
    Failure = 1,  ///< an unexpected internal failure
    BadInput = 2, ///< a usage error or bad input (command line, file, model, parameter)
    Fell = 3,     ///< walk: the robot fell
    LinkLost = 4, ///< walk: the link to the robot was lost
    IoError = 5,  ///< a file could not be opened, read or written
};

/// Thrown for a bad command line or bad input; main() prints it and exits with BadInput.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Thrown when a file cannot be opened, read or written; main() exits with IoError.
class IoFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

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
