#pragma once

#include "session/SessionEstimates.h"

#include <QObject>
#include <QStringList>

#include <functional>

class QMainWindow;
class QMenu;

namespace zmp::widgets {
class EstimateDialog;
class HLawEditor;
class ParameterPanel;
class SessionAnalysisDialog;
} // namespace zmp::widgets

namespace zmp::app {

/// The Sessions menu's analysis entries (issue 14): "Estimate α and H…" (widgets::EstimateDialog)
/// and "H law…" (widgets::HLawEditor), on the sessions chosen in the browser, else the sessions
/// being replayed, else files the operator picks; both put values into the parameter panel's
/// pending set, never apply them. Sessions are read on a worker thread (core's
/// session::SessionEstimates), so the window never freezes on long recordings.
class AnalysisWiring : public QObject {
    Q_OBJECT
public:
    AnalysisWiring(QMainWindow& window, QMenu& sessions, widgets::ParameterPanel& parameters);

    /// The session browser's selection (SessionBrowser::selectedPaths), when there is one.
    void setSelection(std::function<QStringList()> selected);
    /// The sessions to use: the browser's selection, else the ones replayed (their windows'
    /// files); empty when there are none (the operator is then asked for files).
    QStringList sessionsToUse() const;

    widgets::EstimateDialog* estimateDialog() const { return estimate_; }
    widgets::HLawEditor* hlawEditor() const { return hlaw_; }

public slots:
    /// Sessions ▸ Estimate α and H…: the dialog on sessionsToUse(), or on files asked for.
    void estimate();
    /// Sessions ▸ H law…: the editor on sessionsToUse(), or on files asked for.
    void editHLaw();
    /// Shows the dialog and reads `paths` into it.
    void estimateFrom(const QStringList& paths);
    /// Shows the editor and reads `paths` into it.
    void fitFrom(const QStringList& paths);

private:
    /// `dialog` on sessionsToUse(), else on files asked for.
    void openOn(widgets::SessionAnalysisDialog& dialog, int& generation);
    /// Asks for session files (a dialog that does not block the window) and reads them into
    /// `dialog`.
    void askForSessions(widgets::SessionAnalysisDialog& dialog, int& generation);
    /// Shows `dialog`, reads `paths` on a worker thread and gives the estimates to `dialog` on
    /// this thread; a reading overtaken by a newer one for the same `generation` is dropped.
    void read(widgets::SessionAnalysisDialog& dialog, const QStringList& paths, int& generation);

    QMainWindow& window_;
    widgets::EstimateDialog* estimate_ = nullptr;
    widgets::HLawEditor* hlaw_ = nullptr;
    std::function<QStringList()> selected_;
    int estimateGeneration_ = 0;
    int hlawGeneration_ = 0;
};

} // namespace zmp::app
