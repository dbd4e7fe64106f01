#pragma once

#include "control/ControlSamples.h"
#include "control/SvrTrainer.h"

#include <QPointF>
#include <QWidget>

#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace zmp::widgets {

/// What a training shows (issue 14): the cross-validated RMS error of each grid point (in grid
/// order: C, then ε, then γ, as docs/controller.md lists them), the chosen one marked; and the
/// model's surface, the correction over e for three Δe (the teacher's 10th, 50th and 90th
/// percentiles), over the teacher's own points. Degrees and millimetres on the axes (the
/// edge); SI inside.
class SvrTrainingCharts : public QWidget {
    Q_OBJECT
public:
    explicit SvrTrainingCharts(QWidget* parent = nullptr);

    /// A new grid of `points` points: every error unknown.
    void startGrid(int points);
    /// Point `index`'s error (rad^2), as it arrives.
    void setPointError(int index, double cvMse_rad2);
    /// The finished training: the chosen point marked, the surface drawn over the rows.
    void showResult(const control::TrainingResult& result, const control::ControlSamples& rows);

    /// For tests: the grid chart's points (index, RMS error in degrees), the surface's curves
    /// (e in mm, correction in degrees) and the teacher's points drawn.
    std::vector<QPointF> gridPoints() const;
    std::vector<std::vector<QPointF>> surfaceCurves() const;
    std::size_t teacherPointCount() const;

    /// The most teacher points drawn (every n-th row beyond it).
    static constexpr int kMaxTeacherPoints = 4000;

private:
    void drawGrid();

    QwtPlot* grid_ = nullptr;
    QwtPlotCurve* errors_ = nullptr;
    QwtPlotMarker* chosen_ = nullptr;
    QwtPlot* surface_ = nullptr;
    QwtPlotCurve* teacher_ = nullptr;
    std::vector<QwtPlotCurve*> model_;
    std::vector<double> mse_; ///< NaN until known
};

} // namespace zmp::widgets
