#include "TextTable.h"

#include <algorithm>

namespace zmp::experiment {

QString TextTable::render() const {
    std::vector<qsizetype> widths;
    for (const QString& c : columns) {
        widths.push_back(c.size());
    }
    for (const QStringList& row : rows) {
        for (qsizetype i = 0; i < row.size(); ++i) {
            if (static_cast<std::size_t>(i) >= widths.size()) {
                widths.push_back(0);
            }
            widths[static_cast<std::size_t>(i)] =
                std::max(widths[static_cast<std::size_t>(i)], row[i].size());
        }
    }
    const auto line = [&widths](const QStringList& cells) {
        QString out;
        for (qsizetype i = 0; i < cells.size(); ++i) {
            const bool last = i + 1 == cells.size();
            out += last ? cells[i] : cells[i].leftJustified(widths[static_cast<std::size_t>(i)]);
            if (!last) {
                out += QLatin1Char(' ');
            }
        }
        while (out.endsWith(QLatin1Char(' '))) {
            out.chop(1);
        }
        return out + QLatin1Char('\n');
    };
    QString out;
    if (!title.isEmpty()) {
        out += title + QLatin1Char('\n');
    }
    out += line(columns);
    for (const QStringList& row : rows) {
        out += line(row);
    }
    for (const QString& n : notes) {
        out += n + QLatin1Char('\n');
    }
    return out;
}

} // namespace zmp::experiment
