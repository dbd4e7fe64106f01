#pragma once
// A dialog the window opened without blocking (QDialog::open), found by its objectName among the
// application's visible top-level widgets: how a GUI test answers the console's questions.
#include <QApplication>
#include <QWidget>

namespace zmp::test {

template <typename T> T* visibleDialog(const char* name) {
    for (QWidget* w : QApplication::topLevelWidgets()) {
        if (auto* d = qobject_cast<T*>(w);
            d && d->objectName() == QLatin1String(name) && d->isVisible()) {
            return d;
        }
    }
    return nullptr;
}

} // namespace zmp::test
