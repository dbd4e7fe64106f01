#pragma once
// zmpctl session's subcommands that live in files of their own (registered in
// SessionCommand.cpp), and what they share.

#include "session/SessionError.h"

#include <QString>
#include <QStringList>

#include <string>

namespace zmp::cli {

int runSessionList(const QStringList& arguments);
int runSessionNote(const QStringList& arguments);
int runSessionMark(const QStringList& arguments);

/// A session file's problem as zmpctl's exit codes: I/O is 5 (IoFailure), anything wrong with
/// the file or the request is bad input, 2 (UsageError).
[[noreturn]] void throwAsExitCode(const session::SessionError& e);

/// `text` safe to print on a terminal: control characters (ESC sequences in a file's name or a
/// note) shown as '?'.
std::string printable(const std::string& text);

} // namespace zmp::cli
