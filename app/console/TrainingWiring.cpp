#include "TrainingWiring.h"

#include "widgets/ControllerPanel.h"
#include "widgets/SvrTrainingDialog.h"

#include <QAction>
#include <QMenu>
#include <QWidget>

namespace zmp::app {

TrainingWiring::TrainingWiring(QWidget& window, QMenu& sessions,
                               widgets::ControllerPanel& controller,
                               std::function<QStringList()> selected)
    : QObject(&window)
    , window_(window)
    , controller_(controller)
    , selected_(std::move(selected)) {
    auto* action = sessions.addAction(tr("&Train SVR…"), this, &TrainingWiring::openDialog);
    action->setObjectName("actionTrainSvr");
}

void TrainingWiring::openDialog() {
    if (dialog_ == nullptr) {
        dialog_ = new widgets::SvrTrainingDialog(selected_, &window_);
        // Pending only: the operator's Apply sends it (ParameterPanel), never this. A model
        // the panel refuses is said in the dialog, with the panel's reason.
        connect(dialog_, &widgets::SvrTrainingDialog::loadRequested, this,
                [this](const QString& path) {
                    if (!controller_.loadModel(path)) {
                        dialog_->setStatus(tr("Refused: load: %1").arg(controller_.refusal()));
                    }
                });
    }
    dialog_->show();
    dialog_->raise();
    dialog_->activateWindow();
}

} // namespace zmp::app
