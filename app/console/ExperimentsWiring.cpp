#include "ExperimentsWiring.h"

#include "DefaultSvr.h"
#include "RecentSessions.h"

#include "experiment/BackgroundExperiment.h"
#include "experiment/Sweep.h"
#include "experiment/Table1.h"
#include "experiment/Table2.h"
#include "widgets/ExperimentDialog.h"
#include "widgets/ExperimentWindow.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QMenu>
#include <QStandardPaths>
#include <QThread>

namespace zmp::app {

namespace {

using Kind = widgets::ExperimentDialog::Kind;

QString defaultFolder(Kind kind) {
    const QString name = kind == Kind::Table1   ? QStringLiteral("table1")
                         : kind == Kind::Table2 ? QStringLiteral("table2")
                                                : QStringLiteral("sweep");
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("experiments/%1-%2")
                      .arg(name, QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss")));
}

experiment::BackgroundExperiment::Body bodyOf(const widgets::ExperimentDialog& d) {
    switch (d.kind()) {
    case Kind::Table1:
        return [spec = d.table1()](experiment::Experiment& e) {
            const auto r = experiment::runTable1(e, spec);
            return experiment::ExperimentReport{r.table(), r.toJson({}), {}, {}, false, 0};
        };
    case Kind::Table2:
        return [spec = d.table2()](experiment::Experiment& e) {
            const auto r = experiment::runTable2(e, spec);
            return experiment::ExperimentReport{r.table(), r.toJson({}), {}, {}, false, 0};
        };
    case Kind::Sweep:
        break;
    }
    return [spec = d.sweep()](experiment::Experiment& e) {
        auto r = experiment::runSweep(e, spec);
        return experiment::ExperimentReport{r.table(), r.toJson({}), r, {}, false, 0};
    };
}

bool needsSvr(const widgets::ExperimentDialog& d) {
    return d.kind() == Kind::Table2 || d.controller() == "svr";
}

void run(QWidget& window, RecentSessions& recent, const robot::RobotDescription& robot,
         const widgets::ExperimentDialog& d) {
    auto* view = new widgets::ExperimentWindow(d.windowTitle(), &window);
    view->setAttribute(Qt::WA_DeleteOnClose);
    QObject::connect(view, &widgets::ExperimentWindow::openSessionRequested, &recent,
                     &RecentSessions::open);
    view->show();
    experiment::ExperimentSetup setup;
    setup.name = d.kind() == Kind::Table1   ? "table1"
                 : d.kind() == Kind::Table2 ? "table2"
                                            : "sweep";
    setup.robot = robot;
    setup.seeds.clear();
    for (int s = 1; s <= d.seeds(); ++s) {
        setup.seeds.push_back(static_cast<std::uint64_t>(s));
    }
    setup.steps = d.steps();
    setup.folder = d.folder().toStdString();
    setup.workers = std::max(1, QThread::idealThreadCount());
    if (needsSvr(d)) {
        try {
            const auto model = defaultSvrModelPath();
            if (!model) {
                view->showFailure(QObject::tr("the SVR needs the default model in "
                                              "resources/control (scripts/train-default-svr)"));
                return;
            }
            setup.svr = loadSvrController(*model);
        } catch (const std::exception& e) {
            view->showFailure(QString::fromUtf8(e.what()));
            return;
        }
    }
    // The run belongs to its window: closing the window cancels it (the walks hold).
    auto* job = new experiment::BackgroundExperiment(std::move(setup), bodyOf(d), view);
    QObject::connect(job, &experiment::BackgroundExperiment::progressed, view,
                     &widgets::ExperimentWindow::showProgress);
    QObject::connect(view, &widgets::ExperimentWindow::cancelRequested, job,
                     &experiment::BackgroundExperiment::cancel);
    QObject::connect(job, &experiment::BackgroundExperiment::finished, view,
                     [view, job](bool ok, const QString& why) {
                         if (ok) {
                             view->showReport(job->report());
                         } else {
                             view->showFailure(why);
                         }
                     });
    job->start();
}

} // namespace

void ExperimentsWiring::connect(QWidget& window, QMenu& menu, RecentSessions& recent,
                                const robot::RobotDescription& robot) {
    const auto add = [&](Kind kind, const QString& text, const QString& name) {
        auto* action = menu.addAction(text);
        action->setObjectName(name);
        QObject::connect(action, &QAction::triggered, &window, [&window, &recent, robot, kind] {
            auto* d = new widgets::ExperimentDialog(kind, defaultFolder(kind), &window);
            d->setAttribute(Qt::WA_DeleteOnClose);
            QObject::connect(d, &QDialog::accepted, &window,
                             [&window, &recent, robot, d] { run(window, recent, robot, *d); });
            d->open(); // window-modal, returns at once: the emergency stop stays reachable
        });
    };
    add(Kind::Table1, QObject::tr("Table &1: α_e and H_e…"),
        QStringLiteral("actionExperimentTable1"));
    add(Kind::Table2, QObject::tr("Table &2: XN_RMS and NM_RMS…"),
        QStringLiteral("actionExperimentTable2"));
    add(Kind::Sweep, QObject::tr("&Sweep α and H…"), QStringLiteral("actionExperimentSweep"));
}

} // namespace zmp::app
