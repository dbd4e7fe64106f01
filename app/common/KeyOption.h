#pragma once
// --key FILE, alike in the three programs (docs/cli.md, "Keys"): the link's key read from its
// file, its errors mapped onto the exit codes.

#include "CliOptions.h"

#include "link/Authenticator.h"

#include <optional>

namespace zmp::cli {

/// The option itself, for a parser to add.
QCommandLineOption keyOption();

/// The key of --key, or none when it was not given (an unauthenticated link). Throws
/// UsageError for a malformed key or one readable by others, IoFailure for a file that cannot
/// be read.
std::optional<link::LinkKey> keyFromOption(const CliParser& parser);

} // namespace zmp::cli
