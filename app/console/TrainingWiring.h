#pragma once

#include "widgets/SvrTrainingDialog.h" // complete for QPointer

#include <QObject>
#include <QPointer>
#include <QStringList>

#include <functional>

class QMenu;
class QWidget;

namespace zmp::widgets {
class ControllerPanel;
} // namespace zmp::widgets

namespace zmp::app {

/// Sessions ▸ Train SVR… (issue 14): opens the training dialog (one, non-modal, raised when it
/// is open already) and hands a saved model to the controller panel as the pending model.
/// `selected` is the session browser's selection where there is a browser; files can always be
/// added with a file dialog.
class TrainingWiring : public QObject {
    Q_OBJECT
public:
    TrainingWiring(QWidget& window, QMenu& sessions, widgets::ControllerPanel& controller,
                   std::function<QStringList()> selected = {});

    /// The dialog, once opened (nullptr before).
    widgets::SvrTrainingDialog* dialog() const { return dialog_; }

public slots:
    void openDialog();

private:
    QWidget& window_;
    widgets::ControllerPanel& controller_;
    std::function<QStringList()> selected_;
    QPointer<widgets::SvrTrainingDialog> dialog_;
};

} // namespace zmp::app
