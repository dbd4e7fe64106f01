#pragma once

#include "session/EstimatedParameters.h"
#include "session/SessionEstimates.h"

#include "widgets/SessionAnalysisDialog.h"

#include <optional>

class QCheckBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace zmp::widgets {

class ParameterPanel;

/// "Estimate α and H" (issue 14): α_e and H_e (eqs. 9-10) of each session and over all of them,
/// each row naming its session, as `zmpctl session estimate` computes them
/// (session::SessionEstimates). Use puts the chosen row's α_e and H_e into the parameter panel's
/// pending set (session::withEstimate): shown in the preview, pending, never applied here. An
/// H_e outside [0, 1] is shown with why (the measured ZMP left the foot) and put in, clamped,
/// only when the operator ticks the box for it.
class EstimateDialog : public SessionAnalysisDialog {
    Q_OBJECT
public:
    enum Column { SessionColumn, SwingTimeColumn, StepsColumn, AlphaColumn, HColumn, NoteColumn };

    explicit EstimateDialog(ParameterPanel& parameters, QWidget* parent = nullptr);

    /// Shows `estimates` (replacing what was shown); the row over all sessions is chosen when
    /// there are several, else the one session.
    void setEstimates(session::SessionEstimates estimates) override;
    /// Says that sessions are being read (the table is emptied, Use disabled).
    void setReading(const QStringList& paths) override;

    QTableWidget* table() const { return table_; }
    /// The row over all sessions (the last), or -1 when there is none.
    int pooledRow() const;
    /// The row chosen (selected), or -1.
    int chosenRow() const;
    /// The estimate of table row `row`, if it has one.
    std::optional<estimation::SwingEstimate> estimateAt(int row) const;
    /// What Use would do now (the chosen row, the box), on the panel's pending set.
    std::optional<session::EstimatedParameters> planned() const;
    QCheckBox* clampBox() const { return clamp_; }
    QPushButton* useButton() const { return use_; }

public slots:
    /// Puts the chosen row's α_e and H_e into the pending set; false when nothing was put in.
    bool use();

private:
    void fillRow(int row, const QString& name, const QString& tooltip,
                 const std::optional<session::SessionEstimate>& result, const QString& note);
    void showPlan();

    ParameterPanel& parameters_;
    session::SessionEstimates estimates_;
    QTableWidget* table_ = nullptr;
    QCheckBox* clamp_ = nullptr;
    QLabel* plan_ = nullptr;
    QPushButton* use_ = nullptr;
};

} // namespace zmp::widgets
