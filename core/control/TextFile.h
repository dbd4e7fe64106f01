#pragma once
// Files read and written the one way every command does (docs/reliability.md, "Inputs, outputs
// and files"): read with a bound, written whole or not at all, never onto a file being read.

#include "control/Errors.h"

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>

namespace zmp::control {

/// The bounds of what a command reads (one home for them; docs/cli.md lists them).
namespace bounds {
/// A text input (CSV, model, scaling, sidecar, robot description, gait cycle): 64 MiB.
inline constexpr std::size_t kTextFileBytes = std::size_t{64} << 20;
/// One line of a text input: 16 MiB (a 200,000-column header is 4 MB).
inline constexpr std::size_t kLineBytes = std::size_t{16} << 20;
/// Columns of a CSV table.
inline constexpr std::size_t kCsvColumns = 1'000'000;
/// Rows of a CSV table a command holds in memory (a streamed one, filter or cop, has none).
inline constexpr std::size_t kCsvRows = 10'000'000;
} // namespace bounds

/// Reads the whole of `in` when it holds at most `limit` bytes; InputError "SOURCE: more than
/// N bytes ..." otherwise (a device such as /dev/zero never ends), FileError when a read fails.
std::string readBounded(std::istream& in, const std::string& source,
                        std::size_t limit = bounds::kTextFileBytes);

/// Opens `path` for reading and hands the stream to `read`; FileError (naming the file and the
/// system's reason) when it cannot be opened or a read fails, InputError when it is larger
/// than bounds::kTextFileBytes (`read` gets the whole text, already within the bound).
template <typename Read> auto withInputFile(const std::filesystem::path& path, Read&& read) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) {
        throw FileError("cannot read " + path.string() + ": it is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw FileError("cannot open " + path.string() + ": " + std::strerror(errno));
    }
    std::istringstream text(readBounded(in, path.string()));
    return read(text);
}

/// True when `a` and `b` name the same file (device and inode: symlinks and hard links seen
/// through); false when either does not exist.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

/// InputError "OUTPUT is the input INPUT: ..." when `output` is one of `inputs` (sameFile).
void refuseOutputOnInput(const std::filesystem::path& output,
                         std::initializer_list<std::filesystem::path> inputs);

/// A file written whole or not at all: the text goes to a temporary file in the same folder,
/// which commit() renames onto the file (a symlink's target), so that a reader never sees it
/// half written and a failure leaves the old file as it was. Dropped uncommitted, the
/// temporary file is removed.
class ReplacingFile {
public:
    /// FileError when the temporary file cannot be made (the folder is missing, read-only).
    explicit ReplacingFile(const std::filesystem::path& path);
    ~ReplacingFile();
    ReplacingFile(const ReplacingFile&) = delete;
    ReplacingFile& operator=(const ReplacingFile&) = delete;

    std::ostream& stream() { return out_; }
    /// Flushes, syncs and renames into place; FileError (the old file untouched) when a write
    /// failed.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    std::ofstream out_;
    bool committed_ = false;
};

/// Writes `text` to `path` through a ReplacingFile; FileError when that fails.
void writeTextFile(const std::filesystem::path& path, const std::string& text);

} // namespace zmp::control
