// zmpctl filter: the Butterworth low-pass (section V) over the columns of a CSV table, streamed
// from standard input to standard output.
#include "CliOptions.h"
#include "Command.h"
#include "NumericCsv.h"

#include "signal/ButterworthDesign.h"
#include "signal/ButterworthLowPass.h"

#include <cstdio>
#include <optional>
#include <vector>

namespace zmp::cli {

int runFilter(const QStringList& arguments) {
    CliParser parser(QStringLiteral("filter"),
                     QStringLiteral("Butterworth low-pass of every column of a CSV table read on "
                                    "standard input (a t_s column passes unchanged); the same "
                                    "header and the filtered rows on standard output."));
    parser.addOption(
        {QStringLiteral("cutoff"), QStringLiteral("Cutoff frequency (Hz)."), QStringLiteral("HZ")});
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Sample rate of the rows (Hz)."),
                      QStringLiteral("HZ")});
    parser.addOption({QStringLiteral("order"), QStringLiteral("Filter order, 1 to 8 (default 2)."),
                      QStringLiteral("N")});
    parser.addOption(
        {QStringLiteral("from-rest"),
         QStringLiteral("Start every channel from 0 instead of from its first value.")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    for (const char* required : {"cutoff", "rate"}) {
        if (!parser.isSet(QString::fromLatin1(required))) {
            throw UsageError(
                QStringLiteral("--%1 is required").arg(QLatin1String(required)).toStdString());
        }
    }
    const double rate = parser.number(QStringLiteral("rate"), 0, 1e-9, 1e9);
    const double cutoff = parser.number(QStringLiteral("cutoff"), 0, 1e-12, 1e9);
    const int order = static_cast<int>(parser.integer(
        QStringLiteral("order"), 2, signal::kMinButterworthOrder, signal::kMaxButterworthOrder));
    if (cutoff >= rate / 2) {
        throw UsageError(
            QStringLiteral("--cutoff: %1 Hz must lie below half the sample rate (%2 Hz)")
                .arg(cutoff)
                .arg(rate / 2)
                .toStdString());
    }

    LineInput in;
    NumericCsvReader reader(in);
    // Time is not a signal: filtering it would delay the clock (our choice; see docs/cli.md).
    const qsizetype time = reader.column(QStringLiteral("t_s"));
    const std::size_t width = static_cast<std::size_t>(reader.header().size());
    signal::ButterworthLowPass filter(order, cutoff, rate, width);
    CsvWriter out(stdout);
    out.header(reader.header());

    std::vector<double> row;
    std::vector<double> filtered(width);
    bool first = true;
    while (reader.next(row)) {
        if (first && !parser.isSet(QStringLiteral("from-rest"))) {
            filter.reset(row); // as if each column had held its first value for ever
        }
        first = false;
        filter.process(row, filtered);
        if (time >= 0) {
            filtered[static_cast<std::size_t>(time)] = row[static_cast<std::size_t>(time)];
        }
        for (const double v : filtered) {
            out.number(v);
        }
        out.endRow();
    }
    out.finish();
    return Ok;
}

} // namespace zmp::cli
