#include "widgets/RunComparison.h"

#include "widgets/DecimalText.h"

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>

#include <cmath>
#include <numbers>

namespace zmp::widgets {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QwtPlot* makePlot(const QString& objectName, const QString& yTitle, QWidget* parent) {
    auto* plot = new QwtPlot(parent);
    plot->setObjectName(objectName);
    plot->setAutoReplot(false);
    plot->setCanvas(new QwtPlotCanvas(plot)); // raster: offscreen too
    plot->setAxisTitle(QwtPlot::xBottom, QObject::tr("t (s)"));
    plot->setAxisTitle(QwtPlot::yLeft, yTitle);
    plot->insertLegend(new QwtLegend(plot), QwtPlot::RightLegend);
    plot->setMinimumHeight(120);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(200, 200, 200), 0, Qt::DotLine);
    grid->attach(plot);
    return plot;
}

void addCurve(QwtPlot* plot, const QString& title, const std::vector<double>& t,
              const std::vector<double>& y, double scale, const QColor& colour, double width) {
    QVector<QPointF> points;
    points.reserve(static_cast<qsizetype>(t.size()));
    for (std::size_t i = 0; i < t.size() && i < y.size(); ++i) {
        points.append({t[i], y[i] * scale});
    }
    auto* curve = new QwtPlotCurve(title);
    curve->setPen(colour, width);
    curve->setSamples(points);
    curve->attach(plot);
}

QTableWidgetItem* cell(double value, int decimals) {
    auto* item = new QTableWidgetItem(std::isfinite(value) ? decimalText(value, decimals)
                                                           : QStringLiteral("—"));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

} // namespace

RunComparison::RunComparison(QWidget* parent)
    : QWidget(parent) {
    setObjectName("runComparison");
    auto* layout = new QVBoxLayout(this);
    note_ = new QLabel(this);
    note_->setObjectName("rerunNote");
    note_->setWordWrap(true);
    note_->setStyleSheet(QStringLiteral("background: #6b4a00; color: white; padding: 4px;"));
    referencePlot_ = makePlot(QStringLiteral("rerunReferencePlot"), tr("X (m)"), this);
    correctionPlot_ = makePlot(QStringLiteral("rerunCorrectionPlot"), tr("correction (°)"), this);
    table_ = new QTableWidget(0, 4, this);
    table_->setObjectName("rerunIndexes");
    table_->setHorizontalHeaderLabels({tr("XN_RMS recorded"), tr("XN_RMS re-run"),
                                       tr("NM_RMS recorded (°)"), tr("NM_RMS re-run (°)")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(referencePlot_);
    splitter->addWidget(correctionPlot_);
    splitter->addWidget(table_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 3);
    splitter->setStretchFactor(2, 2);
    layout->addWidget(note_);
    layout->addWidget(splitter, 1);
}

void RunComparison::setRuns(const Trace& trace, const session::WalkIndexes& recorded,
                            const session::WalkIndexes& rerun, const QString& note) {
    note_->setText(note);
    for (QwtPlot* plot : {referencePlot_, correctionPlot_}) {
        plot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    }
    // Recorded: broad and pale, behind; re-run: thin, in front (the same where they agree).
    addCurve(referencePlot_, tr("X_ZMP (measured)"), trace.t_s, trace.zmp_m, 1.0,
             QColor(120, 120, 120), 1.0);
    addCurve(referencePlot_, tr("X_ZMP_ref recorded"), trace.t_s, trace.refRecorded_m, 1.0,
             QColor(220, 60, 40, 110), 4.0);
    addCurve(referencePlot_, tr("X_ZMP_ref re-run"), trace.t_s, trace.refRerun_m, 1.0,
             QColor(0, 90, 200), 1.5);
    addCurve(correctionPlot_, tr("recorded"), trace.t_s, trace.correctionRecorded_rad, kDegPerRad,
             QColor(220, 60, 40, 110), 4.0);
    addCurve(correctionPlot_, tr("re-run"), trace.t_s, trace.correctionRerun_rad, kDegPerRad,
             QColor(0, 90, 200), 1.5);
    referencePlot_->replot();
    correctionPlot_->replot();

    const std::size_t steps = std::max(recorded.steps.size(), rerun.steps.size());
    table_->setRowCount(static_cast<int>(steps + 1));
    QStringList rows{tr("walk")};
    const auto fill = [&](int row, double xr, double xn, double nr, double nn) {
        table_->setItem(row, 0, cell(xr, 4));
        table_->setItem(row, 1, cell(xn, 4));
        table_->setItem(row, 2, cell(nr, 3));
        table_->setItem(row, 3, cell(nn, 3));
    };
    fill(0, recorded.xnRms, rerun.xnRms, recorded.nmRms_deg, rerun.nmRms_deg);
    for (std::size_t i = 0; i < steps; ++i) {
        const auto* r = i < recorded.steps.size() ? &recorded.steps[i] : nullptr;
        const auto* x = i < rerun.steps.size() ? &rerun.steps[i] : nullptr;
        rows << tr("step %1").arg(x ? x->step : r->step);
        fill(static_cast<int>(i + 1), r ? r->xnRms : NAN, x ? x->xnRms : NAN,
             r ? r->nmRms_deg : NAN, x ? x->nmRms_deg : NAN);
    }
    table_->setVerticalHeaderLabels(rows);
}

} // namespace zmp::widgets
