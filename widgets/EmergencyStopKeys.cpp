#include "widgets/EmergencyStopKeys.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace zmp::widgets {

namespace {

/// Where Space is text the operator types.
bool takesText(const QObject* focus) {
    if (qobject_cast<const QLineEdit*>(focus) || qobject_cast<const QAbstractSpinBox*>(focus)) {
        return true;
    }
    if (const auto* combo = qobject_cast<const QComboBox*>(focus)) {
        return combo->isEditable();
    }
    if (const auto* edit = qobject_cast<const QPlainTextEdit*>(focus)) {
        return !edit->isReadOnly();
    }
    if (const auto* edit = qobject_cast<const QTextEdit*>(focus)) {
        return !edit->isReadOnly();
    }
    return false;
}

} // namespace

EmergencyStopKeys::EmergencyStopKeys(QObject* parent)
    : QObject(parent) {
    qApp->installEventFilter(this);
}

EmergencyStopKeys::~EmergencyStopKeys() {
    if (qApp) {
        qApp->removeEventFilter(this);
    }
}

bool EmergencyStopKeys::isEmergencyStop(const QKeyEvent& event, const QObject* focus) {
    if (event.key() == Qt::Key_Escape) {
        return true;
    }
    const auto modifiers = event.modifiers() & ~Qt::KeypadModifier;
    return event.key() == Qt::Key_Space && modifiers == Qt::NoModifier && !takesText(focus);
}

bool EmergencyStopKeys::eventFilter(QObject* watched, QEvent* event) {
    // ShortcutOverride comes first (a dialog's or a drop-down's own Esc handling starts there):
    // taken, it stops any shortcut; the press that follows is the one that stops the robot.
    const auto type = event->type();
    if (type != QEvent::KeyPress && type != QEvent::ShortcutOverride) {
        return QObject::eventFilter(watched, event);
    }
    auto* key = static_cast<QKeyEvent*>(event);
    QObject* focus = QApplication::focusObject();
    if (!isEmergencyStop(*key, focus ? focus : watched)) {
        return QObject::eventFilter(watched, event);
    }
    if (type == QEvent::ShortcutOverride) {
        event->accept(); // a key event, not a shortcut: the press is delivered, and filtered here
        return true;
    }
    if (!key->isAutoRepeat()) {
        emit triggered();
    }
    return true;
}

} // namespace zmp::widgets
