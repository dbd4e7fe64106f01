#include "AnalysisWiring.h"

#include "ReplayWindow.h"

#include "widgets/EstimateDialog.h"
#include "widgets/FileChooser.h"
#include "widgets/HLawEditor.h"

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenu>
#include <QThread>

#include <memory>

namespace zmp::app {

AnalysisWiring::AnalysisWiring(QMainWindow& window, QMenu& sessions,
                               widgets::ParameterPanel& parameters)
    : QObject(&window)
    , window_(window)
    , estimate_(new widgets::EstimateDialog(parameters, &window))
    , hlaw_(new widgets::HLawEditor(parameters, &window)) {
    setObjectName("analysisWiring");
    sessions.addAction(tr("&Estimate α and H…"), this, &AnalysisWiring::estimate)
        ->setObjectName("actionEstimateAlphaH");
    sessions.addAction(tr("&H law…"), this, &AnalysisWiring::editHLaw)->setObjectName("actionHLaw");
    const std::pair<widgets::SessionAnalysisDialog*, int*> dialogs[] = {
        {estimate_, &estimateGeneration_}, {hlaw_, &hlawGeneration_}};
    for (const auto& entry : dialogs) {
        widgets::SessionAnalysisDialog* dialog = entry.first;
        int* generation = entry.second;
        connect(dialog, &widgets::SessionAnalysisDialog::chooseSessions, this,
                [this, dialog, generation] { askForSessions(*dialog, *generation); });
    }
}

void AnalysisWiring::setSelection(std::function<QStringList()> selected) {
    selected_ = std::move(selected);
}

QStringList AnalysisWiring::sessionsToUse() const {
    if (selected_) {
        if (QStringList paths = selected_(); !paths.isEmpty()) {
            return paths;
        }
    }
    QStringList replayed;
    for (const ReplayWindow* replay : window_.findChildren<ReplayWindow*>()) {
        if (!replayed.contains(replay->path())) {
            replayed << replay->path();
        }
    }
    return replayed;
}

void AnalysisWiring::estimate() {
    openOn(*estimate_, estimateGeneration_);
}

void AnalysisWiring::editHLaw() {
    openOn(*hlaw_, hlawGeneration_);
}

void AnalysisWiring::estimateFrom(const QStringList& paths) {
    read(*estimate_, paths, estimateGeneration_);
}

void AnalysisWiring::fitFrom(const QStringList& paths) {
    read(*hlaw_, paths, hlawGeneration_);
}

void AnalysisWiring::openOn(widgets::SessionAnalysisDialog& dialog, int& generation) {
    const QStringList paths = sessionsToUse();
    if (!paths.isEmpty()) {
        read(dialog, paths, generation);
    } else {
        askForSessions(dialog, generation);
    }
}

void AnalysisWiring::askForSessions(widgets::SessionAnalysisDialog& dialog, int& generation) {
    widgets::FileChoice choice{dialog.windowTitle(), QString(),
                               tr("Sessions (*.db);;All files (*)")};
    choice.mode = QFileDialog::ExistingFiles;
    widgets::chooseFiles(&window_, choice, [this, &dialog, &generation](const QStringList& chosen) {
        read(dialog, chosen, generation);
    });
}

void AnalysisWiring::read(widgets::SessionAnalysisDialog& dialog, const QStringList& paths,
                          int& generation) {
    dialog.setReading(paths);
    dialog.show();
    dialog.raise();
    std::vector<std::string> files;
    for (const QString& path : paths) {
        files.push_back(QFile::encodeName(path).toStdString());
    }
    const int mine = ++generation;
    auto result = std::make_shared<session::SessionEstimates>();
    QThread* worker = QThread::create(
        [files = std::move(files), result] { *result = session::SessionEstimates::of(files); });
    worker->setObjectName("sessionEstimates");
    // Delivered on this thread (the dialog is this window's child and outlives this object's
    // connections); dropped when a newer reading was asked for.
    connect(worker, &QThread::finished, this, [result, mine, &generation, &dialog] {
        if (mine == generation) {
            dialog.setEstimates(std::move(*result));
        }
    });
    connect(worker, &QThread::finished, worker, &QObject::deleteLater);
    worker->start();
}

} // namespace zmp::app
