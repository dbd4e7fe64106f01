#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace zmp::widgets {

/// Disturbances for the built-in simulated robot (issue 13, "Tune with a preview"): a push as
/// an impulse in N·s or as a force in N for a duration, extra noise on every force reading, a
/// link drop of some milliseconds. Each button asks for one; the panel is disabled, with the
/// reason shown, when the robot is not the built-in simulated one (or not connected).
class DisturbancePanel : public QWidget {
    Q_OBJECT
public:
    explicit DisturbancePanel(QWidget* parent = nullptr);

    /// Why the panel cannot be used now, shown in it; empty: it can.
    void setUnavailable(const QString& why);
    QString unavailableReason() const;

signals:
    /// N·s at the torso, positive forward.
    void impulseRequested(double impulseNs);
    /// N at the torso, positive forward, for `durationS` seconds.
    void forceRequested(double forceN, double durationS);
    /// N, the standard deviation added to every force reading from now on (0: none).
    void sensorNoiseRequested(double sigmaN);
    /// Every byte either way lost for `durationS` seconds.
    void linkDropRequested(double durationS);

private:
    QDoubleSpinBox* spin(const char* name, double min, double max, double value, int decimals,
                         const QString& unit);
    QPushButton* button(const QString& text, const char* name);

    QLabel* reason_ = nullptr;
    QWidget* controls_ = nullptr;
};

} // namespace zmp::widgets
