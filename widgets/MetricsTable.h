#pragma once

#include "session/PerformanceIndexes.h"

#include <QWidget>

#include <vector>

class QTableWidget;
class QLabel;

namespace zmp::widgets {

/// The walk's performance indexes as they come, one row a step (its number, samples, XN_RMS and
/// NM_RMS, eqs. 12-13 before the mean), and the walk's means over its finished steps in the
/// last row. Live from BalanceLoop::stepFinished; a new walk starts a new table.
class MetricsTable : public QWidget {
    Q_OBJECT
public:
    explicit MetricsTable(QWidget* parent = nullptr);

    /// The steps shown and their means (eqs. 12-13).
    session::WalkIndexes walk() const;
    QTableWidget* table() const { return table_; }

public slots:
    /// A new walk: the table empties.
    void beginWalk();
    /// A step ended (BalanceLoop::stepFinished's arguments).
    void addStep(int step, double xnRms, double nmRmsDeg, qulonglong samples);

private:
    void showMean();

    std::vector<session::StepIndexes> steps_;
    QTableWidget* table_;
};

} // namespace zmp::widgets
