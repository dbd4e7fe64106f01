#include "widgets/LivePlots.h"

#include "widgets/ChannelSeries.h"

#include <QCheckBox>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_text.h>

#include <algorithm>

namespace zmp::widgets {

LivePlots::LivePlots(const SampleHistory& history, const Normalisation& normalisation,
                     QWidget* parent)
    : QWidget(parent)
    , history_(history) {
    setObjectName("livePlots");
    auto* layout = new QVBoxLayout(this);
    normalisedBox_ = new QCheckBox(tr("Normalised (paper's scale: X_S, 25°, 10°, 55°)"), this);
    normalisedBox_->setObjectName("normalisedBox");
    normalisedBox_->setChecked(normalised_);
    connect(normalisedBox_, &QCheckBox::toggled, this, &LivePlots::setNormalised);
    layout->addWidget(normalisedBox_);

    zmpPlot_ = makePlot(tr("X_ZMP and its reference"), zmpChannels(normalisation),
                        {QColor(0, 90, 200), QColor(220, 60, 40)});
    zmpPlot_->setObjectName("zmpPlot");
    anglePlot_ = makePlot(tr("Angles"), angleChannels(normalisation),
                          {QColor(60, 160, 60), QColor(140, 60, 170), QColor(230, 150, 20)});
    anglePlot_->setObjectName("anglePlot");
    layout->addWidget(zmpPlot_, 1);
    layout->addWidget(anglePlot_, 1);

    connect(&timer_, &QTimer::timeout, this, &LivePlots::refresh);
    setRefreshRate(30.0);
    updateAxes();
}

QwtPlot* LivePlots::makePlot(const QString& title, const std::vector<Channel>& channels,
                             const std::vector<QColor>& colours) {
    auto* plot = new QwtPlot(QwtText(title), this);
    // QwtPlot's own MinimumExpanding makes its size hint its minimum: it must shrink to fit
    // 1280x720 (tst_main_window::fitsTheSmallScreensAndEveryDockIsInView).
    plot->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    plot->setAutoReplot(false);
    plot->insertLegend(new QwtLegend(plot), QwtPlot::BottomLegend);
    plot->setAxisTitle(QwtPlot::xBottom, tr("robot time (s)"));
    auto* canvas = new QwtPlotCanvas(plot); // raster canvas: works offscreen and everywhere
    canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, true);
    plot->setCanvas(canvas);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(200, 200, 200), 0, Qt::DotLine);
    grid->attach(plot);
    for (std::size_t i = 0; i < channels.size(); ++i) {
        auto* curve = new QwtPlotCurve(channels[i].name);
        curve->setPen(colours[i % colours.size()], 1.5);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
        // Thousands of points on a few hundred pixels: let Qwt drop what cannot be seen.
        curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
        curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
        auto* series = new ChannelSeries(history_, channels[i], normalised_);
        curve->setData(series); // the curve owns the series
        series_.push_back(series);
        channels_.push_back(channels[i]);
        curve->attach(plot);
    }
    return plot;
}

void LivePlots::setNormalised(bool normalised) {
    normalised_ = normalised;
    if (normalisedBox_->isChecked() != normalised) {
        normalisedBox_->setChecked(normalised);
    }
    for (auto* s : series_) {
        s->setNormalised(normalised);
    }
    shownRevision_ = ~std::uint64_t{0};
    updateAxes();
    refresh();
}

void LivePlots::setRefreshRate(double hz) {
    hz = std::clamp(hz, 1.0, 60.0); // a display refreshes at 60 Hz: more is wasted work
    timer_.start(static_cast<int>(1000.0 / hz));
}

void LivePlots::updateAxes() {
    if (normalised_) {
        zmpPlot_->setAxisTitle(QwtPlot::yLeft, tr("X_ZMP / X_S"));
        anglePlot_->setAxisTitle(QwtPlot::yLeft, tr("angle / its scale"));
        zmpPlot_->setAxisScale(QwtPlot::yLeft, -1.2, 1.2);
        anglePlot_->setAxisScale(QwtPlot::yLeft, -1.2, 1.2);
    } else {
        zmpPlot_->setAxisTitle(QwtPlot::yLeft, tr("X_ZMP (mm)"));
        anglePlot_->setAxisTitle(QwtPlot::yLeft, tr("angle (°)"));
        zmpPlot_->setAxisAutoScale(QwtPlot::yLeft, true);
        anglePlot_->setAxisAutoScale(QwtPlot::yLeft, true);
    }
}

void LivePlots::refresh() {
    if (history_.revision() == shownRevision_ || !isVisible()) {
        return;
    }
    shownRevision_ = history_.revision();
    const double end = std::max(history_.latestTime(), history_.window());
    for (auto* plot : {zmpPlot_, anglePlot_}) {
        plot->setAxisScale(QwtPlot::xBottom, end - history_.window(), end);
        plot->replot();
    }
    ++replots_;
}

} // namespace zmp::widgets
