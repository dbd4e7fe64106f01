#pragma once

#include "session/SessionSchema.h"

#include <cstddef>
#include <string>

namespace zmp::session {

/// "INSERT OR FAIL INTO table (columns but the key) VALUES (?, ...), ..." for `rows` rows: the
/// table's first column is its key (seq), which SQLite numbers itself. OR FAIL: a refused row
/// ends the statement without undoing its earlier rows, which spares SQLite the statement
/// journal a many-row statement would otherwise keep; the writer rolls the whole transaction
/// back on any failure, so nothing of a failed write stays either way.
std::string insertSql(const TableShape& table, std::size_t rows = 1);

} // namespace zmp::session
