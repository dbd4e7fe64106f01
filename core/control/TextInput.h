#pragma once

#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zmp::control {

/// Reads a text file line by line and counts lines, so that every parser of this folder (model,
/// scaling, sidecar, CSV) reports errors the same way: "source:line: what is wrong".
class LineReader {
public:
    LineReader(std::istream& in, std::string source);

    /// Reads the next line (without its '\n' or "\r\n"); false at the end of the input.
    bool next();
    std::string_view line() const { return line_; }
    int number() const { return number_; }
    const std::string& source() const { return source_; }

    /// Throws InputError "source:line: message" for the current line.
    [[noreturn]] void fail(const std::string& message) const;
    /// Throws InputError "source: message" (for problems of the file as a whole).
    [[noreturn]] void failFile(const std::string& message) const;

private:
    std::istream& in_;
    std::string source_;
    std::string line_;
    int number_ = 0;
};

std::string_view trim(std::string_view text);
/// Tokens separated by spaces or tabs.
std::vector<std::string_view> splitWhitespace(std::string_view text);
/// Cells separated by `separator`, each trimmed.
std::vector<std::string_view> splitCells(std::string_view text, char separator);

/// The whole token as a finite number (C locale, optional leading '+'); nullopt otherwise.
std::optional<double> parseFinite(std::string_view token);
/// The whole token as an integer; nullopt otherwise (or when it overflows long long).
std::optional<long long> parseInteger(std::string_view token);

/// Text from a file or a command line, fit to quote in a message (a hostile input must not write
/// control codes to a terminal): printable UTF-8 as it is, C0 controls, DEL and bytes that are
/// not UTF-8 as \xNN, C1 controls and U+FFFD as \u{NNNN}; cut to `limit` characters, then
/// "...". The one escaping rule of every program (cli::printable is this for a QString).
std::string printable(std::string_view text, std::size_t limit = 40);

/// A number with 17 significant digits, as printf's "%.17g" and libsvm's files write it.
std::string formatExact(double value);
/// The shortest text that reads back as exactly `value` (for people and CSV).
std::string formatShortest(double value);

} // namespace zmp::control
