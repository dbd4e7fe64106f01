#include "ExperimentsWiring.h"

#include "ConsoleSession.h"
#include "DefaultSvr.h"

#include "experiment/BackgroundExperiment.h"
#include "robot/DescriptionLoader.h"
#include "widgets/ExperimentFiles.h"
#include "widgets/ExperimentWindow.h"
#include "widgets/SessionBrowser.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>

namespace zmp::app {

namespace {

using Kind = widgets::ExperimentDialog::Kind;

// A new folder each run, under the data folder the Sessions dock lists: an earlier run's
// sessions are never written over (Experiment refuses them anyway).
QString defaultFolder(Kind kind) {
    return QDir(ConsoleSession::dataFolder())
        .filePath(QStringLiteral("experiments/%1-%2")
                      .arg(widgets::ExperimentDialog::nameOf(kind),
                           QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")));
}

void showDockOf(QWidget* w) {
    for (; w; w = w->parentWidget()) {
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            dock->show();
            dock->raise();
            return;
        }
    }
}

} // namespace

ExperimentsWiring::ExperimentsWiring(QMainWindow& window, QMenu& menu,
                                     widgets::SessionBrowser& browser)
    : QObject(&window)
    , window_(window)
    , browser_(browser) {
    setObjectName(QStringLiteral("experimentsWiring"));
    const std::pair<Kind, QString> items[] = {
        {Kind::Table1, tr("Table &1: α_e and H_e…")},
        {Kind::Table2, tr("Table &2: XN_RMS and NM_RMS…")},
        {Kind::Sweep, tr("&Sweep α and H…")},
        {Kind::Figures, tr("&Figures…")},
    };
    for (const auto& [kind, text] : items) {
        auto* action = menu.addAction(text, this, [this, k = kind] { ask(k); });
        action->setObjectName(QStringLiteral("actionExperiment_") +
                              widgets::ExperimentDialog::nameOf(kind));
    }
}

void ExperimentsWiring::ask(Kind kind) {
    auto* d = new widgets::ExperimentDialog(kind, defaultFolder(kind), &window_);
    d->setAttribute(Qt::WA_DeleteOnClose);
    connect(d, &widgets::ExperimentDialog::runAsked, this,
            [this, d](const widgets::ExperimentDialog::Request& request) {
                if (run(*d, request)) {
                    d->close(); // it runs: its window shows the rest
                }
            });
    d->show(); // not modal: the emergency stop stays within reach
    dialog_ = d;
}

bool ExperimentsWiring::run(widgets::ExperimentDialog& dialog,
                            widgets::ExperimentDialog::Request request) {
    experiment::ExperimentSetup setup = std::move(request.setup);
    setup.robot = robot::paperRobot(); // the twin, as zmpctl experiment's
    if (request.needsSvr) {
        try {
            const auto model = defaultSvrModelPath();
            if (!model) {
                dialog.refuse(tr("the SVR needs the default model in resources/control "
                                 "(scripts/train-default-svr makes it)"));
                return false;
            }
            setup.svr = loadSvrController(*model);
        } catch (const std::exception& e) {
            dialog.refuse(tr("the default SVR model: %1").arg(QString::fromUtf8(e.what())));
            return false;
        }
    }
    const QString folder = QString::fromStdString(setup.folder);
    auto* view = new widgets::ExperimentWindow(dialog.windowTitle(), folder, &window_);
    view->setAttribute(Qt::WA_DeleteOnClose);
    // The run belongs to its window: closing the window cancels it (the walks hold).
    auto* job =
        new experiment::BackgroundExperiment(std::move(setup), std::move(request.body), view);
    connect(job, &experiment::BackgroundExperiment::planned, view,
            &widgets::ExperimentWindow::setPlanned);
    connect(job, &experiment::BackgroundExperiment::progressed, view,
            &widgets::ExperimentWindow::addProgress);
    connect(view, &widgets::ExperimentWindow::cancelRequested, job, [job, view] {
        view->showCancelling();
        job->cancel();
    });
    connect(job, &experiment::BackgroundExperiment::finished, view,
            [this, job, view, folder](bool ok, const QString& why) {
                if (!ok) {
                    view->showFailure(why);
                    return;
                }
                experiment::ExperimentReport report = job->report();
                // Drawn here, on the window's thread (Qwt's plots are widgets).
                widgets::writeExperimentFiles(report, folder);
                view->showReport(report, job->experiment()->interrupted());
                browser_.addFolder(folder); // the walks, to replay
                showDockOf(&browser_);
            });
    view->show();
    view_ = view;
    job->start();
    return true;
}

} // namespace zmp::app
