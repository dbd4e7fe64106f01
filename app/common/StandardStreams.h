#pragma once
// What the three programs do with their standard streams, alike (docs/cli.md, "Output"):
// machine-readable numbers whatever the locale, and a failed write reported, never lost.

namespace zmp::cli {

/// Call first in main(), before anything opens a file: a standard stream the caller closed
/// (`>&-`) is held by /dev/null opened the wrong way round, so that no file the program opens
/// later takes its number (printf would write into a recording) and a write to it fails.
void guardStandardStreams();

/// Call after the QCoreApplication is made (it sets LC_ALL from the environment): numbers
/// printed with printf use '.' whatever LC_NUMERIC says (0.001, never 0,001).
void useLocaleFreeNumbers();

/// Flushes standard output. When a write to it failed (a full disk, a closed stream), says so
/// on standard error ("PROGRAM: cannot write the standard output: REASON") and returns
/// IoError; otherwise returns `status`. A status that already says a failure is kept.
int finishStandardOutput(const char* program, int status);

} // namespace zmp::cli
