#include "widgets/SvrTrainingCharts.h"

#include "control/SvrController.h"

#include <QHBoxLayout>
#include <QPen>

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace zmp::widgets {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr int kSurfaceSamples = 101;

QwtPlot* makePlot(const QString& title, const QString& x, const QString& y, QWidget* parent) {
    auto* plot = new QwtPlot(QwtText(title), parent);
    plot->setAxisTitle(QwtPlot::xBottom, x);
    plot->setAxisTitle(QwtPlot::yLeft, y);
    plot->setCanvasBackground(Qt::white);
    plot->setMinimumSize(300, 220);
    auto* grid = new QwtPlotGrid;
    grid->setPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
    grid->attach(plot);
    return plot;
}

QwtPlotCurve* dots(const QString& title, const QColor& colour, int size, QwtPlot* plot) {
    auto* curve = new QwtPlotCurve(title);
    curve->setStyle(QwtPlotCurve::NoCurve);
    curve->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(size, size)));
    curve->attach(plot);
    return curve;
}

double percentile(std::vector<double> values, double q) {
    std::sort(values.begin(), values.end());
    const auto at = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
    return values[at];
}

std::vector<QPointF> pointsOf(const QwtPlotCurve* curve) {
    std::vector<QPointF> points;
    for (std::size_t i = 0; i < curve->dataSize(); ++i) {
        points.push_back(curve->sample(i));
    }
    return points;
}

} // namespace

SvrTrainingCharts::SvrTrainingCharts(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    grid_ = makePlot(tr("Cross-validation"), tr("grid point (C, then ε, then γ)"),
                     tr("CV RMS error (°)"), this);
    grid_->setObjectName("svrGridChart");
    errors_ = dots(tr("CV error"), QColor(31, 119, 180), 7, grid_);
    errors_->setStyle(QwtPlotCurve::Sticks);
    errors_->setPen(QColor(31, 119, 180, 90));
    chosen_ = new QwtPlotMarker(tr("chosen"));
    chosen_->setSymbol(new QwtSymbol(QwtSymbol::Star2, QBrush(QColor(214, 39, 40)),
                                     QPen(QColor(214, 39, 40)), QSize(15, 15)));
    chosen_->setVisible(false);
    chosen_->attach(grid_);
    surface_ = makePlot(tr("Model against the teacher"), tr("e (mm)"), tr("correction (°)"), this);
    surface_->setObjectName("svrSurfaceChart");
    surface_->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    teacher_ = dots(tr("teacher (PD)"), QColor(150, 150, 150), 3, surface_);
    const QColor colours[] = {QColor(44, 160, 44), QColor(31, 119, 180), QColor(255, 127, 14)};
    for (const QColor& c : colours) {
        auto* curve = new QwtPlotCurve;
        curve->setPen(QPen(c, 2.0));
        curve->setRenderHint(QwtPlotItem::RenderAntialiased);
        curve->attach(surface_);
        model_.push_back(curve);
    }
    layout->addWidget(grid_, 1);
    layout->addWidget(surface_, 1);
}

void SvrTrainingCharts::startGrid(int points) {
    mse_.assign(static_cast<std::size_t>(std::max(points, 0)),
                std::numeric_limits<double>::quiet_NaN());
    chosen_->setVisible(false);
    teacher_->setSamples(QVector<QPointF>{});
    for (QwtPlotCurve* curve : model_) {
        curve->setSamples(QVector<QPointF>{});
        curve->setTitle(QString());
    }
    grid_->setAxisScale(QwtPlot::xBottom, 0, std::max(points, 1) + 1);
    drawGrid();
    surface_->replot();
}

void SvrTrainingCharts::setPointError(int index, double cvMse_rad2) {
    if (index >= 0 && static_cast<std::size_t>(index) < mse_.size()) {
        mse_[static_cast<std::size_t>(index)] = cvMse_rad2;
        drawGrid();
    }
}

void SvrTrainingCharts::drawGrid() {
    QVector<QPointF> points;
    for (std::size_t i = 0; i < mse_.size(); ++i) {
        if (std::isfinite(mse_[i])) {
            points.append({static_cast<double>(i + 1), std::sqrt(mse_[i]) * kDegrees});
        }
    }
    errors_->setBaseline(0.0);
    errors_->setSamples(points);
    grid_->replot();
}

void SvrTrainingCharts::showResult(const control::TrainingResult& result,
                                   const control::ControlSamples& rows) {
    for (std::size_t i = 0; i < result.grid.size(); ++i) {
        const control::GridPoint& p = result.grid[i];
        if (i < mse_.size()) {
            mse_[i] = p.cvMse_rad2;
        }
        if (p.parameters.c == result.chosen.c && p.parameters.epsilon == result.chosen.epsilon &&
            p.parameters.gamma == result.chosen.gamma) {
            chosen_->setValue(static_cast<double>(i + 1), std::sqrt(p.cvMse_rad2) * kDegrees);
            chosen_->setVisible(true);
        }
    }
    drawGrid();

    const Eigen::Index n = rows.features.rows();
    if (n == 0) {
        return;
    }
    const Eigen::Index stride = std::max<Eigen::Index>(1, n / kMaxTeacherPoints);
    QVector<QPointF> teacher;
    for (Eigen::Index i = 0; i < n; i += stride) {
        teacher.append({rows.features(i, 0) * 1e3, rows.targets_rad(i) * kDegrees});
    }
    teacher_->setSamples(teacher);
    // The rows' features: the ZMP's error (e, Δe) or the CoM's, whichever teacher they are of.
    const bool com = rows.kind == control::SvrFeatures::ComError;
    const QString error = com ? tr("CoM error") : tr("e");
    const QString change = com ? tr("Δ CoM error") : tr("Δe");
    surface_->setAxisTitle(QwtPlot::xBottom, tr("%1 (mm)").arg(error));
    teacher_->setTitle(com ? tr("teacher (CoM-state PD)") : tr("teacher (PD)"));

    // The change is already per period (control/SvrController.h): the model reads the two
    // feature values only.
    control::SvrController controller(result.model, result.scaling, result.features);
    const double eLow = rows.features.col(0).minCoeff();
    const double eHigh = rows.features.col(0).maxCoeff();
    const std::vector<double> changes(rows.features.col(1).data(), rows.features.col(1).data() + n);
    const double quantiles[] = {0.1, 0.5, 0.9};
    for (std::size_t k = 0; k < model_.size(); ++k) {
        const double de = percentile(changes, quantiles[k]);
        QVector<QPointF> curve;
        for (int j = 0; j < kSurfaceSamples; ++j) {
            const double e = eLow + (eHigh - eLow) * j / (kSurfaceSamples - 1);
            curve.append({e * 1e3, controller.correctionOf({e, de}) * kDegrees});
        }
        model_[k]->setSamples(curve);
        model_[k]->setTitle(tr("model, %1 = %2 mm").arg(change).arg(de * 1e3, 0, 'g', 3));
    }
    surface_->replot();
}

std::vector<QPointF> SvrTrainingCharts::gridPoints() const {
    return pointsOf(errors_);
}

std::vector<std::vector<QPointF>> SvrTrainingCharts::surfaceCurves() const {
    std::vector<std::vector<QPointF>> curves;
    for (const QwtPlotCurve* curve : model_) {
        curves.push_back(pointsOf(curve));
    }
    return curves;
}

std::size_t SvrTrainingCharts::teacherPointCount() const {
    return teacher_->dataSize();
}

} // namespace zmp::widgets
