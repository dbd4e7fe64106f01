#include "widgets/SessionSortProxy.h"

#include "widgets/SessionTableModel.h"

namespace zmp::widgets {

SessionSortProxy::SessionSortProxy(QObject* parent)
    : QSortFilterProxyModel(parent) {
    setSortRole(SessionTableModel::kSortRole);
    setFilterKeyColumn(-1); // every column
    setFilterCaseSensitivity(Qt::CaseInsensitive);
    setSortCaseSensitivity(Qt::CaseInsensitive);
}

bool SessionSortProxy::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    const QVariant a = left.data(sortRole());
    const QVariant b = right.data(sortRole());
    if (!a.isValid() || !b.isValid()) {
        // Unknowns last in either order: the view reverses lessThan for a descending sort.
        const bool ascending = sortOrder() == Qt::AscendingOrder;
        if (a.isValid() == b.isValid()) {
            return false;
        }
        return ascending ? a.isValid() : !a.isValid();
    }
    if (a.typeId() == QMetaType::QString && b.typeId() == QMetaType::QString) {
        return a.toString().compare(b.toString(), sortCaseSensitivity()) < 0;
    }
    return a.toDouble() < b.toDouble();
}

} // namespace zmp::widgets
