#pragma once

#include "widgets/SvrTrainingRun.h"

#include <QDialog>
#include <QStringList>

#include <cstddef>
#include <functional>

class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace zmp::widgets {

class SvrTrainingCharts;

/// Sessions ▸ Train SVR… (issue 14): an SVR trained on the PD teacher's rows of the chosen
/// sessions, on a worker thread (SvrTrainingRun) with a progress bar and Cancel; the grid of
/// C, ε (factors of the targets' standard deviation) and γ and the folds as typed (a list that
/// does not parse is refused, never replaced); the charts of the CV error and of the model
/// against the teacher; the fit's error. Save writes MODEL, MODEL.scale and MODEL.meta
/// (control::saveTraining); Load into controller hands the saved model to the controller panel
/// as the pending model (loadRequested), which the operator applies, or not.
class SvrTrainingDialog : public QDialog {
    Q_OBJECT
public:
    /// `selected`: the session browser's selection, when there is a browser (its button hidden
    /// otherwise); files can always be added with a file dialog.
    explicit SvrTrainingDialog(std::function<QStringList()> selected = {},
                               QWidget* parent = nullptr);

    QStringList sessions() const;
    void setSessions(const QStringList& paths);
    SvrTrainingRun& run() { return run_; }
    SvrTrainingCharts& charts() { return *charts_; }
    /// The status line (what the dialog is doing, or why it refused).
    QString status() const;
    /// The model last saved ("" before Save).
    QString savedModel() const { return saved_; }

    /// The most grid points a training takes (each is `folds` libsvm fits).
    static constexpr std::size_t kMaxGridPoints = 1000;

public slots:
    /// Starts training (refused, said in the status line, without sessions or with a grid
    /// that does not parse or has more than kMaxGridPoints points). Returns whether it started.
    bool train();
    void cancel();
    /// Saves the last training as `path` (+ .scale, .meta); false and the reason shown when
    /// refused.
    bool saveTo(const QString& path);
    /// Emits loadRequested with the saved model.
    void loadIntoController();
    /// The status line's text (also for the wiring: the controller panel's refusal of a load).
    void setStatus(const QString& text);

signals:
    void loadRequested(const QString& modelPath);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void addFiles();
    void chooseSaveFile();
    void onFinished();
    void updateButtons();

    std::function<QStringList()> selected_;
    SvrTrainingRun run_;
    QListWidget* sessions_ = nullptr;
    QLineEdit* c_ = nullptr;
    QLineEdit* epsilon_ = nullptr;
    QLineEdit* gamma_ = nullptr;
    QSpinBox* folds_ = nullptr;
    QSpinBox* workers_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* result_ = nullptr;
    SvrTrainingCharts* charts_ = nullptr;
    QPushButton* train_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* load_ = nullptr;
    QString saved_;
    QString folder_;
};

} // namespace zmp::widgets
