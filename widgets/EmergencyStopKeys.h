#pragma once

#include <QObject>

class QKeyEvent;

namespace zmp::widgets {

/// The emergency stop's keys, everywhere in the application: an event filter on the
/// application object, so that it sees every key press before any widget, shortcut or dialog
/// does (a modal dialog, an open drop-down, a file dialog, a focused field included).
///  - Esc, with or without modifiers, always;
///  - Space, without modifiers, unless the focus is where Space is typed text (a line edit, a
///    spin box, an editable drop-down, a text editor): there it types a space. Elsewhere it is
///    the emergency stop and never presses a focused button.
/// The key press is consumed: Esc never also closes a dialog, Space never also clicks.
/// Auto-repeats are consumed without asking again.
class EmergencyStopKeys : public QObject {
    Q_OBJECT
public:
    /// Installs itself on the application (removed when destroyed).
    explicit EmergencyStopKeys(QObject* parent = nullptr);
    ~EmergencyStopKeys() override;

    /// Whether `event` (a key press with the focus on `focus`) is the emergency stop.
    static bool isEmergencyStop(const QKeyEvent& event, const QObject* focus);

signals:
    void triggered();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace zmp::widgets
