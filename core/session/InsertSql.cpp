#include "session/InsertSql.h"

namespace zmp::session {

std::string insertSql(const TableShape& table, std::size_t rows) {
    std::string row = "(";
    row += placeholders(table.columns.size() - 1);
    row += ')';
    std::string sql =
        "INSERT OR FAIL INTO " + table.name + " (" + columnList(table, false) + ") VALUES ";
    for (std::size_t i = 0; i < rows; ++i) {
        if (i) {
            sql += ", ";
        }
        sql += row;
    }
    return sql;
}

} // namespace zmp::session
