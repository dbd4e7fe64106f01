#pragma once

#include "loop/ParameterSet.h"

#include <QWidget>

#include <vector>

class QLabel;

namespace zmp::widgets {

/// Editors for every parameter of a model, made from its metadata (name, unit, range,
/// decimals, description): a spin box per number, a combo box per choice. Each edit makes a new
/// whole ParameterSet (the next version) and emits it; edits that take effect only at the next
/// step boundary are marked until the loop reports that version in force.
class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(loop::ParameterSet initial, QWidget* parent = nullptr);

    const loop::ParameterSet& current() const { return set_; }
    /// The editor of `name` (a QDoubleSpinBox or a QComboBox), for tests and shortcuts.
    QWidget* editor(const std::string& name) const;

public slots:
    /// The loop reports the newest version wholly in force: clears the "at next step" marks.
    void setAppliedVersion(quint32 version);

signals:
    void edited(zmp::loop::ParameterSetPtr set);

private:
    void apply(std::size_t index, double value);

    loop::ParameterSet set_;
    std::vector<QWidget*> editors_;
    std::vector<QLabel*> pendingMarks_;
    std::vector<quint32> pendingSince_;
};

} // namespace zmp::widgets
