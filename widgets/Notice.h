#pragma once

#include <QMessageBox>

namespace zmp::widgets {

/// A message box that does not block its window: the emergency stop's button stays within reach
/// while it is up (a static QMessageBox::warning is application-modal). It deletes itself when
/// closed; its object name lets a test find it.
inline QMessageBox* showNotice(QWidget* parent, QMessageBox::Icon icon, const QString& title,
                               const QString& text, const QString& objectName = {}) {
    auto* box = new QMessageBox(icon, title, text, QMessageBox::Ok, parent);
    box->setObjectName(objectName);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::NonModal);
    box->show();
    return box;
}

} // namespace zmp::widgets
