#include "widgets/DisturbancePanel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace zmp::widgets {

DisturbancePanel::DisturbancePanel(QWidget* parent)
    : QWidget(parent) {
    setObjectName("disturbancePanel");
    auto* outer = new QVBoxLayout(this);
    reason_ = new QLabel(this);
    reason_->setObjectName("disturbanceUnavailable");
    reason_->setWordWrap(true);
    reason_->hide();
    outer->addWidget(reason_);
    controls_ = new QWidget(this);
    outer->addWidget(controls_);
    auto* form = new QFormLayout(controls_);

    // Ranges: the simulator takes any value; these keep a click from being absurd (the paper's
    // robot is 1.3 kg: 1 N·s is a push it does not survive).
    auto* impulse = spin("impulse", -5, 5, 0.3, 2, QStringLiteral(" N·s"));
    auto* push = button(tr("Push"), "pushButton");
    auto* impulseRow = new QHBoxLayout;
    impulseRow->addWidget(impulse, 1);
    impulseRow->addWidget(push);
    form->addRow(tr("Impulse"), impulseRow);
    connect(push, &QPushButton::clicked, this,
            [this, impulse] { emit impulseRequested(impulse->value()); });

    auto* force = spin("force", -100, 100, 2, 1, QStringLiteral(" N"));
    auto* duration = spin("forceDuration", 0.01, 10, 0.5, 2, QStringLiteral(" s"));
    auto* apply = button(tr("Apply"), "forceButton");
    auto* forceRow = new QHBoxLayout;
    forceRow->addWidget(force, 1);
    forceRow->addWidget(duration, 1);
    forceRow->addWidget(apply);
    form->addRow(tr("Force for"), forceRow);
    connect(apply, &QPushButton::clicked, this,
            [this, force, duration] { emit forceRequested(force->value(), duration->value()); });

    auto* noise = spin("sensorNoise", 0, 50, 0.5, 2, QStringLiteral(" N"));
    auto* setNoise = button(tr("Set"), "noiseButton");
    auto* noiseRow = new QHBoxLayout;
    noiseRow->addWidget(noise, 1);
    noiseRow->addWidget(setNoise);
    form->addRow(tr("Sensor noise σ"), noiseRow);
    connect(setNoise, &QPushButton::clicked, this,
            [this, noise] { emit sensorNoiseRequested(noise->value()); });

    auto* drop = spin("linkDrop", 1, 10000, 200, 0, QStringLiteral(" ms"));
    auto* dropButton = button(tr("Drop"), "dropButton");
    auto* dropRow = new QHBoxLayout;
    dropRow->addWidget(drop, 1);
    dropRow->addWidget(dropButton);
    form->addRow(tr("Link drop"), dropRow);
    connect(dropButton, &QPushButton::clicked, this,
            [this, drop] { emit linkDropRequested(drop->value() * 1e-3); });
}

QDoubleSpinBox* DisturbancePanel::spin(const char* name, double min, double max, double value,
                                       int decimals, const QString& unit) {
    auto* s = new QDoubleSpinBox(controls_);
    s->setObjectName(QString::fromLatin1(name));
    s->setDecimals(decimals);
    s->setRange(min, max);
    s->setValue(value);
    s->setSuffix(unit);
    s->setToolTip(tr("from %1 to %2%3").arg(min).arg(max).arg(unit));
    return s;
}

QPushButton* DisturbancePanel::button(const QString& text, const char* name) {
    auto* b = new QPushButton(text, controls_);
    b->setObjectName(QString::fromLatin1(name));
    return b;
}

void DisturbancePanel::setUnavailable(const QString& why) {
    controls_->setEnabled(why.isEmpty());
    reason_->setText(why);
    reason_->setVisible(!why.isEmpty());
}

QString DisturbancePanel::unavailableReason() const {
    return reason_->text();
}

} // namespace zmp::widgets
