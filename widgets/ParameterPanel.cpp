#include "widgets/ParameterPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>

#include <cmath>

namespace zmp::widgets {

ParameterPanel::ParameterPanel(loop::ParameterSet initial, QWidget* parent)
    : QWidget(parent)
    , set_(std::move(initial)) {
    setObjectName("parameterPanel");
    auto* form = new QFormLayout(this);
    const auto specs = set_.model().specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const auto& spec = specs[i];
        QWidget* editor = nullptr;
        if (spec.isChoice()) {
            auto* combo = new QComboBox(this);
            for (const auto& c : spec.choices) {
                combo->addItem(QString::fromStdString(c));
            }
            combo->setCurrentIndex(static_cast<int>(set_.value(i)));
            connect(combo, &QComboBox::currentIndexChanged, this,
                    [this, i](int index) { apply(i, index); });
            editor = combo;
        } else {
            auto* spin = new QDoubleSpinBox(this);
            spin->setDecimals(spec.decimals);
            spin->setRange(spec.min, spec.max);
            spin->setSingleStep(std::pow(10.0, -spec.decimals) * 10.0);
            spin->setValue(set_.value(i));
            spin->setKeyboardTracking(false); // one edit per finished entry, not per keystroke
            if (!spec.unit.empty()) {
                spin->setSuffix(QStringLiteral(" ") + QString::fromStdString(spec.unit));
            }
            connect(spin, &QDoubleSpinBox::valueChanged, this,
                    [this, i](double value) { apply(i, value); });
            editor = spin;
        }
        editor->setObjectName(QString::fromStdString("edit-" + spec.name));
        const QString effect = spec.effect == loop::Effect::NextStep
                                   ? tr("Takes effect at the next step.")
                                   : tr("Takes effect at once.");
        editor->setToolTip(QString::fromStdString(spec.description) + QStringLiteral("\n") +
                           effect);
        auto* mark = new QLabel(tr("at next step"), this);
        mark->setObjectName(QString::fromStdString("pending-" + spec.name));
        mark->setStyleSheet(QStringLiteral("color: #b06000"));
        mark->setVisible(false);
        auto* row = new QHBoxLayout;
        row->addWidget(editor, 1);
        row->addWidget(mark);
        form->addRow(QString::fromStdString(spec.label), row);
        editors_.push_back(editor);
        pendingMarks_.push_back(mark);
        pendingSince_.push_back(0);
    }
}

QWidget* ParameterPanel::editor(const std::string& name) const {
    const auto i = set_.model().find(name);
    return i ? editors_[*i] : nullptr;
}

void ParameterPanel::apply(std::size_t index, double value) {
    const auto& spec = set_.model().specs()[index];
    set_ = set_.with(spec.name, value); // the editors' ranges keep it valid
    if (spec.effect == loop::Effect::NextStep) {
        pendingSince_[index] = set_.version();
        pendingMarks_[index]->setVisible(true);
    }
    emit edited(std::make_shared<const loop::ParameterSet>(set_));
}

void ParameterPanel::setAppliedVersion(quint32 version) {
    for (std::size_t i = 0; i < pendingMarks_.size(); ++i) {
        if (pendingSince_[i] != 0 && pendingSince_[i] <= version) {
            pendingSince_[i] = 0;
            pendingMarks_[i]->setVisible(false);
        }
    }
}

} // namespace zmp::widgets
