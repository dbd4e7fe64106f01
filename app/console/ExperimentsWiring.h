#pragma once

#include "widgets/ExperimentDialog.h"
#include "widgets/ExperimentWindow.h"

#include <QObject>
#include <QPointer>

class QMainWindow;
class QMenu;

namespace zmp::widgets {
class SessionBrowser;
}

namespace zmp::app {

/// Experiments ▸ Table 1…, Table 2…, Sweep…, Figures… (issue 15): each asks its options
/// (widgets::ExperimentDialog, zmpctl experiment's options and limits), runs the experiment on
/// the twin off the window's thread (experiment::BackgroundExperiment, the body zmpctl runs) and
/// shows its progress, Cancel, then its table, heat map and figures (widgets::ExperimentWindow);
/// the files zmpctl writes go beside the sessions (widgets::writeExperimentFiles), and the
/// sessions' folder opens in the Sessions dock for replay. The live robot is never touched: the
/// walks are on simulated robots of their own.
class ExperimentsWiring : public QObject {
    Q_OBJECT
public:
    ExperimentsWiring(QMainWindow& window, QMenu& menu, widgets::SessionBrowser& browser);

    /// The dialog open now (the last one asked), or null.
    widgets::ExperimentDialog* dialog() const { return dialog_; }
    /// The window of the last experiment run, or null once closed.
    widgets::ExperimentWindow* window() const { return view_; }

private:
    void ask(widgets::ExperimentDialog::Kind kind);
    /// Starts it in a window of its own; false when it could not start (the dialog says why).
    bool run(widgets::ExperimentDialog& dialog, widgets::ExperimentDialog::Request request);

    QMainWindow& window_;
    widgets::SessionBrowser& browser_;
    QPointer<widgets::ExperimentDialog> dialog_;
    QPointer<widgets::ExperimentWindow> view_;
};

} // namespace zmp::app
