#pragma once

#include "loop/ParameterSpec.h"

#include <QLineEdit>

#include <optional>

namespace zmp::widgets {

/// The editor of one number parameter. What the operator types stays as typed: it is never
/// clamped, rounded or put back by the editor (a spin box turned "0.8" in a 0–0.15 m field into
/// 0.000 m and applied it). The owner checks the number against the parameter's range (core's
/// loop::ParameterModel::check) and shows a refusal here with setProblem(). Up and Down step by
/// one increment within the range.
class ParameterField : public QLineEdit {
    Q_OBJECT
public:
    explicit ParameterField(const loop::ParameterSpec& spec, QWidget* parent = nullptr);

    /// Shows `value` (the spec's decimals) and clears any problem.
    void showValue(double value);
    /// The number in the text as typed (a '.' or the locale's decimal separator; the unit may
    /// follow), or nullopt when it is not one.
    std::optional<double> typedValue() const;
    /// Whether the text is still the value last shown.
    bool isUnchanged() const { return text() == shown_; }
    /// Marks the field refused (red, the reason as its tooltip), or clears that with "".
    void setProblem(const QString& problem);
    QString problem() const { return problem_; }

signals:
    /// The operator finished an entry (Return, or focus left) that changed the text.
    void entered();

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

private:
    QString format(double value) const;

    loop::ParameterSpec spec_;
    QString shown_;
    QString problem_;
    QString tooltip_;
};

} // namespace zmp::widgets
