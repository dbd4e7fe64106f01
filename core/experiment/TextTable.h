#pragma once
// An experiment's table as text: what zmpctl prints and the console's window shows, so that
// both say the same thing.

#include <QString>
#include <QStringList>

#include <vector>

namespace zmp::experiment {

struct TextTable {
    QString title;       ///< one line above the table
    QStringList columns; ///< the header
    std::vector<QStringList> rows;
    QStringList notes; ///< lines below the table (orders, the fitted law, the best cell)

    /// Title, header, rows padded by characters (not bytes: "±" is two bytes of UTF-8), notes;
    /// each line ends with a newline.
    QString render() const;
};

} // namespace zmp::experiment
