#pragma once
// One experiment run from the console's Experiments menu, in a window of its own (never modal):
// a progress bar and a line per walk while it walks, Cancel, then its table (ours beside the
// paper's), the sweep's heat map with its best cell, the figures, and where the sessions are.

#include "experiment/ExperimentReport.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableWidget;

namespace zmp::widgets {

class ExperimentWindow : public QWidget {
    Q_OBJECT
public:
    ExperimentWindow(const QString& title, const QString& folder, QWidget* parent = nullptr);

    /// The walks are known: `total` in all.
    void setPlanned(int total);
    /// A walk ended: its progress line.
    void addProgress(const QString& line, int done, int total);
    /// The experiment ended (all of it, or cancelled: `interrupted`, the table then holds the
    /// walks that ended): its table, notes, heat map, figures.
    void showReport(const experiment::ExperimentReport& report, bool interrupted);
    /// It could not run, or stopped on an error: why.
    void showFailure(const QString& why);
    /// Cancel pressed: said until the walks have held.
    void showCancelling();

    QTableWidget* table() const { return table_; }
    QTabWidget* tabs() const { return tabs_; }
    QProgressBar* progress() const { return progress_; }
    QPlainTextEdit* lines() const { return lines_; }
    QPushButton* cancelButton() const { return cancel_; }
    QString status() const;
    /// The heat map (a sweep's); null otherwise.
    QWidget* heatMap() const { return heatMap_; }

signals:
    void cancelRequested();

private:
    QLabel* status_;
    QProgressBar* progress_;
    QPlainTextEdit* lines_;
    QPushButton* cancel_;
    QTabWidget* tabs_;
    QTableWidget* table_;
    QLabel* notes_;
    QWidget* heatMap_ = nullptr;
    int done_ = 0;
    int total_ = 0;
};

} // namespace zmp::widgets
