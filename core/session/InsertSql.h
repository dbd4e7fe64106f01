#pragma once

#include "session/SessionSchema.h"

#include <cstddef>
#include <string>

namespace zmp::session {

/// "INSERT INTO table (columns but the key) VALUES (?, ...), ..." for `rows` rows: the table's
/// first column is its key (seq), which SQLite numbers itself.
std::string insertSql(const TableShape& table, std::size_t rows = 1);

} // namespace zmp::session
