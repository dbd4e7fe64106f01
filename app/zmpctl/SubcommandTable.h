#pragma once
// A zmpctl command made of subcommands (session, experiment): the one way they are listed,
// helped and dispatched.

#include <QStringList>

#include <span>

namespace zmp::cli {

struct Subcommand {
    const char* name;
    const char* summary;
    int (*run)(const QStringList&);
};

/// `arguments` is {"command", SUB, ...}: runs SUB with {SUB, ...}. --help (-h) lists the
/// subcommands on standard output; a missing or unknown one lists them on standard error and
/// throws UsageError.
int runSubcommand(const char* command, std::span<const Subcommand> subs,
                  const QStringList& arguments);

} // namespace zmp::cli
