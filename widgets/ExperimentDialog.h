#pragma once
// Experiments ▸ Table 1… / Table 2… / Sweep…: the options of one experiment (the same as zmpctl
// experiment's, docs/cli.md), checked before it runs.

#include "experiment/Sweep.h"
#include "experiment/Table1.h"
#include "experiment/Table2.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace zmp::widgets {

class ExperimentDialog : public QDialog {
    Q_OBJECT
public:
    enum class Kind { Table1, Table2, Sweep };

    /// `folder`: the sessions' folder offered (the operator may change it).
    ExperimentDialog(Kind kind, const QString& folder, QWidget* parent = nullptr);

    Kind kind() const { return kind_; }
    int seeds() const;
    int steps() const;
    QString folder() const;
    /// The controller (table1, sweep): svr, pd or none.
    std::string controller() const;
    experiment::Table1Spec table1() const;
    experiment::Table2Spec table2() const;
    /// The grid as asked; call only after the dialog accepted (the grid is checked then).
    experiment::SweepSpec sweep() const;

    void accept() override;

private:
    QDoubleSpinBox* number(const QString& name, double min, double max, double value, int decimals);

    Kind kind_;
    QSpinBox* seeds_;
    QSpinBox* steps_;
    QLineEdit* folder_;
    QComboBox* controller_ = nullptr;
    QDoubleSpinBox* alphaFrom_ = nullptr;
    QDoubleSpinBox* alphaTo_ = nullptr;
    QSpinBox* alphaCount_ = nullptr;
    QDoubleSpinBox* hFrom_ = nullptr;
    QDoubleSpinBox* hTo_ = nullptr;
    QSpinBox* hCount_ = nullptr;
    QDoubleSpinBox* stepLength_ = nullptr;
    QDoubleSpinBox* swingTime_ = nullptr;
    QLabel* problem_;
};

} // namespace zmp::widgets
