#pragma once

#include "estimation/HLawFit.h"
#include "session/EstimatedParameters.h"
#include "session/SessionEstimates.h"

#include "widgets/SessionAnalysisDialog.h"

#include <QPointF>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotIntervalCurve;
class QwtPlotMarker;

namespace zmp::widgets {

class ParameterPanel;

/// The H-law editor (issue 14): the (T_s, H_e) points of the chosen sessions (eq. 10), each
/// naming its session (a label on the plot, the table), the least-squares line H = a·T_s + b
/// (eq. 11's form, estimation::fitHLaw, as `zmpctl hlaw --session`) with each point's residual,
/// and the paper's line (eq. 11) for comparison. A walk that is no point (H_e outside [0, 1]: the
/// measured ZMP left the foot; no single T_s) is drawn apart and left out of the fit, saying why.
/// Apply puts the slope and intercept into the parameter panel's pending set
/// (session::withHLaw); Apply there sends them.
class HLawEditor : public SessionAnalysisDialog {
    Q_OBJECT
public:
    enum Column {
        SessionColumn,
        SwingTimeColumn,
        HColumn,
        FittedColumn,
        ResidualColumn,
        NoteColumn
    };
    enum class Series { Fitted, LeftOut, Line, PaperLine };

    explicit HLawEditor(ParameterPanel& parameters, QWidget* parent = nullptr);

    /// Shows `estimates`' points and fits the line through those that are points.
    void setEstimates(session::SessionEstimates estimates) override;
    /// Says that sessions are being read (nothing shown, Apply disabled).
    void setReading(const QStringList& paths) override;

    /// The fitted line, when there is one.
    const std::optional<estimation::HLawFit>& fit() const { return fit_; }
    /// Why there is no line ("" when there is one).
    const QString& fitProblem() const { return fitProblem_; }
    /// The line's equation and residual, or why there is none.
    QString summary() const;
    /// The points drawn of `series` (T_s in s, H).
    std::vector<QPointF> points(Series series) const;
    /// The residual bars: (T_s, H of the line, H_e) of each fitted point.
    std::size_t residualBars() const;
    /// The session labels drawn on the plot.
    QStringList pointLabels() const;
    QTableWidget* table() const { return table_; }
    QwtPlot* plot() const { return plot_; }
    QPushButton* applyButton() const { return apply_; }

public slots:
    /// Puts the fitted slope and intercept into the pending set; false when it cannot.
    bool apply();

private:
    void fitPoints();
    void fillTable();
    void draw();
    QwtPlotCurve* curve(Series s) const { return curves_[static_cast<std::size_t>(s)]; }

    ParameterPanel& parameters_;
    session::SessionEstimates estimates_;
    std::optional<estimation::HLawFit> fit_;
    QString fitProblem_;
    QwtPlot* plot_ = nullptr;
    std::vector<QwtPlotCurve*> curves_;
    QwtPlotIntervalCurve* residuals_ = nullptr;
    std::vector<QwtPlotMarker*> labels_;
    QTableWidget* table_ = nullptr;
    QLabel* summary_ = nullptr;
    QPushButton* apply_ = nullptr;
};

} // namespace zmp::widgets
