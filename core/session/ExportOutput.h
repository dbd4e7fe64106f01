#pragma once

#include <filesystem>
#include <string>

namespace zmp::session {

/// Why `output` may not receive an export of the session `recording`: it is the recording
/// itself (also through a symlink or a hard link) or one of its SQLite companions (-wal, -shm,
/// -journal), which come and go and which, written over, destroy the recording. Empty when it
/// may. The one check of zmpctl session export and the console's export.
std::string exportOutputProblem(const std::filesystem::path& output,
                                const std::filesystem::path& recording);

} // namespace zmp::session
