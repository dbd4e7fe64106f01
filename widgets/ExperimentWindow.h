#pragma once
// One experiment run from the console's Experiments menu: its progress while it walks (with
// Cancel), then its table, the sweep's heat map and the sessions it recorded, each openable
// for replay (docs/results.md).

#include "experiment/BackgroundExperiment.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSplitter;
class QTableWidget;

namespace zmp::widgets {

class ExperimentWindow : public QWidget {
    Q_OBJECT
public:
    explicit ExperimentWindow(const QString& title, QWidget* parent = nullptr);

    /// A walk ended: `line` its progress line.
    void showProgress(const QString& line, int done, int total);
    /// The experiment ended: its table, heat map, sessions.
    void showReport(const experiment::ExperimentReport& report);
    /// It could not run: why.
    void showFailure(const QString& why);

    QTableWidget* table() const { return table_; }
    QListWidget* sessions() const { return sessions_; }
    /// The heat map (a sweep's), null before or for the tables.
    QWidget* heatMap() const { return heatMap_; }
    QLabel* status() const { return status_; }

signals:
    void cancelRequested();
    /// The operator asked to replay a session (double-click or Open).
    void openSessionRequested(const QString& path);

private:
    void openCurrent();

    QLabel* status_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QSplitter* split_;
    QTableWidget* table_;
    QLabel* notes_;
    QListWidget* sessions_;
    QPushButton* open_;
    QWidget* heatMap_ = nullptr;
};

} // namespace zmp::widgets
