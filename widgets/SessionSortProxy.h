#pragma once

#include <QSortFilterProxyModel>

namespace zmp::widgets {

/// The browser's sorting and filtering: by SessionTableModel::kSortRole, numbers as numbers
/// (10 after 9), text without regard to case, an unknown value after every known one whichever
/// the order; the filter is a text found in any column, without regard to case.
class SessionSortProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit SessionSortProxy(QObject* parent = nullptr);

protected:
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;
};

} // namespace zmp::widgets
