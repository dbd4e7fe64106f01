#include "widgets/ParameterField.h"

#include <QKeyEvent>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace zmp::widgets {

ParameterField::ParameterField(const loop::ParameterSpec& spec, QWidget* parent)
    : QLineEdit(parent)
    , spec_(spec) {
    setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    connect(this, &QLineEdit::returnPressed, this, [this] {
        if (!isUnchanged()) {
            emit entered();
        }
    });
}

QString ParameterField::format(double value) const {
    const QString fixed = QLocale::c().toString(value, 'f', spec_.decimals);
    // A value with more digits than the editor's decimals is shown whole, never rounded.
    return QLocale::c().toDouble(fixed) == value ? fixed : QLocale::c().toString(value, 'g', 12);
}

void ParameterField::showValue(double value) {
    shown_ = format(value);
    setText(shown_);
    setProblem({});
}

std::optional<double> ParameterField::typedValue() const {
    QString text = this->text().trimmed();
    const QString unit = QString::fromStdString(spec_.unit);
    if (!unit.isEmpty() && text.endsWith(unit)) {
        text = text.chopped(unit.size()).trimmed();
    }
    bool ok = false;
    double value = QLocale::c().toDouble(text, &ok);
    if (!ok) {
        value = QLocale().toDouble(text, &ok); // "0,8" where the desktop writes it so
    }
    if (!ok) {
        return std::nullopt;
    }
    return value;
}

void ParameterField::setProblem(const QString& problem) {
    if (problem_.isEmpty() && !problem.isEmpty()) {
        tooltip_ = toolTip();
    }
    if (!problem_.isEmpty() && problem.isEmpty()) {
        setToolTip(tooltip_);
    }
    problem_ = problem;
    setProperty("refused", !problem.isEmpty());
    setStyleSheet(problem.isEmpty() ? QString()
                                    : QStringLiteral("QLineEdit { border: 2px solid #c02020; }"));
    if (!problem.isEmpty()) {
        setToolTip(problem);
    }
}

void ParameterField::keyPressEvent(QKeyEvent* event) {
    const bool up = event->key() == Qt::Key_Up;
    if ((up || event->key() == Qt::Key_Down) && event->modifiers() == Qt::NoModifier) {
        // A step from the value typed (or shown), kept within the range: the operator sees
        // the new value before entering it, so nothing is replaced behind their back.
        const double step = std::pow(10.0, -spec_.decimals) * 10.0;
        const double from = typedValue().value_or(QLocale::c().toDouble(shown_));
        setText(format(std::clamp(from + (up ? step : -step), spec_.min, spec_.max)));
        emit entered();
        return;
    }
    QLineEdit::keyPressEvent(event);
}

void ParameterField::focusOutEvent(QFocusEvent* event) {
    QLineEdit::focusOutEvent(event);
    if (!isUnchanged()) {
        emit entered();
    }
}

} // namespace zmp::widgets
