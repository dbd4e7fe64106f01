#pragma once
// Numeric CSV tables on standard input and output, streamed row by row (a header, then rows of
// finite numbers), for the subcommands that transform such tables (filter, cop).

#include "Command.h"
#include "LineInput.h"

#include <QHash>
#include <QString>
#include <QStringList>

#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace zmp::cli {

class NumericCsvReader {
public:
    /// Reads the header; throws UsageError when there is none or a column is unnamed or named
    /// twice. The input's source() names it in messages ("stdin").
    explicit NumericCsvReader(LineInput& in);

    const QStringList& header() const { return header_; }
    /// The column's index, or -1.
    qsizetype column(const QString& name) const { return index_.value(name, -1); }

    /// The next row's cells; false at the end. Blank lines are skipped. Throws UsageError naming
    /// the line and column of a cell that is not a finite number, or a row of the wrong width.
    bool next(std::vector<double>& row);

    /// A UsageError about the current line: "stdin:5: what".
    [[nodiscard]] UsageError errorHere(const QString& what) const;

private:
    LineInput& in_;
    QStringList header_;
    QHash<QString, qsizetype> index_;
    QString line_;
    int lineNumber_ = 1;
};

/// Writes rows to a stdio stream, numbers in their shortest round-trip form.
class CsvWriter {
public:
    explicit CsvWriter(std::FILE* out)
        : out_(out) {}

    void header(const QStringList& names);
    /// Starts or continues the current row.
    void number(double v);
    void text(const char* s);
    /// Ends the row; throws IoFailure when the stream refuses it.
    void endRow();
    /// Flushes the stream; throws IoFailure when that fails (a full disk, a closed pipe).
    void finish();

private:
    void separate();

    std::FILE* out_;
    std::string row_;
    bool rowStarted_ = false;
};

} // namespace zmp::cli
