#include "NumericCsv.h"

#include "CliOptions.h"
#include "Command.h"

#include "control/TextFile.h"

#include <QHash>

#include <charconv>

namespace zmp::cli {

namespace {

QStringList cellsOf(const QString& line) {
    QStringList cells = line.split(QLatin1Char(','));
    for (QString& c : cells) {
        c = c.trimmed();
    }
    return cells;
}

} // namespace

NumericCsvReader::NumericCsvReader(LineInput& in)
    : in_(in) {
    while (in_.next(&line_, lineNumber_)) {
        if (!line_.trimmed().isEmpty()) {
            break;
        }
        ++lineNumber_;
    }
    if (line_.trimmed().isEmpty()) {
        throw UsageError(QStringLiteral("%1: no header line (the input is empty)")
                             .arg(in_.source())
                             .toStdString());
    }
    header_ = cellsOf(line_);
    if (static_cast<std::size_t>(header_.size()) > control::bounds::kCsvColumns) {
        throw errorHere(QStringLiteral("%1 columns: more than %2")
                            .arg(header_.size())
                            .arg(control::bounds::kCsvColumns));
    }
    // A hash of the names (a scan of those before each took > 30 s for 200,000 columns).
    index_.reserve(header_.size());
    for (qsizetype i = 0; i < header_.size(); ++i) {
        if (header_.at(i).isEmpty()) {
            throw errorHere(QStringLiteral("column %1 of the header has no name").arg(i + 1));
        }
        if (index_.contains(header_.at(i))) {
            throw errorHere(QStringLiteral("column '%1' is named twice")
                                .arg(printable(header_.at(i), kQuotedInputChars)));
        }
        index_.insert(header_.at(i), i);
    }
}

UsageError NumericCsvReader::errorHere(const QString& what) const {
    return UsageError(
        QStringLiteral("%1:%2: %3").arg(in_.source()).arg(lineNumber_).arg(what).toStdString());
}

bool NumericCsvReader::next(std::vector<double>& row) {
    do {
        if (!in_.next(&line_, lineNumber_ + 1)) {
            return false;
        }
        ++lineNumber_;
    } while (line_.trimmed().isEmpty());
    const QStringList cells = cellsOf(line_);
    if (cells.size() != header_.size()) {
        throw errorHere(QStringLiteral("%1 cells where the header has %2")
                            .arg(cells.size())
                            .arg(header_.size()));
    }
    row.resize(static_cast<std::size_t>(cells.size()));
    for (qsizetype i = 0; i < cells.size(); ++i) {
        bool ok = false;
        row[static_cast<std::size_t>(i)] = parseNumber(cells.at(i), &ok);
        if (!ok) {
            throw errorHere(QStringLiteral("column '%1': '%2' is not a finite number")
                                .arg(printable(header_.at(i), kQuotedInputChars),
                                     printable(cells.at(i), kQuotedInputChars)));
        }
    }
    return true;
}

void CsvWriter::separate() {
    if (rowStarted_) {
        row_ += ',';
    }
    rowStarted_ = true;
}

void CsvWriter::header(const QStringList& names) {
    for (const QString& n : names) {
        separate();
        row_ += n.toStdString();
    }
    endRow();
}

void CsvWriter::number(double v) {
    separate();
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    row_.append(buffer, result.ptr);
}

void CsvWriter::text(const char* s) {
    separate();
    row_ += s;
}

void CsvWriter::endRow() {
    row_ += '\n';
    if (std::fputs(row_.c_str(), out_) == EOF) {
        throw IoFailure("cannot write to standard output");
    }
    row_.clear();
    rowStarted_ = false;
}

void CsvWriter::finish() {
    if (std::fflush(out_) != 0 || std::ferror(out_)) {
        throw IoFailure("cannot write to standard output");
    }
}

} // namespace zmp::cli
