#include "widgets/LivePlots.h"

#include "widgets/ChannelSeries.h"
#include "widgets/ColorScheme.h"
#include "widgets/LivePlotsCurve.h"
#include "widgets/PlotCursor.h"
#include "widgets/PlotExport.h"
#include "widgets/SupportShading.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPen>
#include <QPushButton>
#include <QVBoxLayout>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace zmp::widgets {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr double kMinAngleSpan_deg = 2.0; // a still angle is drawn flat, not as noise blown up
constexpr double kEqual_s = 1e-9;

/// The measured signal solid, its reference or design dashed (per plot, in order); the colours
/// are the palette's (ColorScheme::plotColours).
const std::vector<std::vector<Qt::PenStyle>>& curveStyles() {
    static const std::vector<std::vector<Qt::PenStyle>> styles = {
        {Qt::SolidLine, Qt::SolidLine, Qt::DashLine},
        {Qt::SolidLine},
        {Qt::SolidLine, Qt::DashLine},
        {Qt::SolidLine, Qt::DashLine},
    };
    return styles;
}

/// The `i`th of `list`, or its last one past its end.
template <typename T> const T& nthOrLast(const std::vector<T>& list, std::size_t i) {
    return list[std::min(i, list.size() - 1)];
}

const std::vector<std::pair<QString, double>>& windowChoices() {
    static const std::vector<std::pair<QString, double>> choices = {
        {QStringLiteral("5 s"), 5},     {QStringLiteral("10 s"), 10},
        {QStringLiteral("20 s"), 20},   {QStringLiteral("30 s"), 30},
        {QStringLiteral("1 min"), 60},  {QStringLiteral("2 min"), 120},
        {QStringLiteral("5 min"), 300}, {QStringLiteral("10 min"), 600},
    };
    return choices;
}

} // namespace

LivePlots::LivePlots(const SampleHistory& history, const Normalisation& normalisation,
                     QWidget* parent)
    : QWidget(parent)
    , history_(history)
    , sensorX_m_(normalisation.xZmpM) {
    setObjectName("livePlots");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(0);
    layout->addWidget(makeControls());
    const auto groups = livePlotChannels(normalisation);
    for (std::size_t i = 0; i < groups.size(); ++i) {
        makePlot(groups[i], i == 0);
        layout->addWidget(plots_.back(), 1);
    }
    makeFootEdges(normalisation);
    applyColours();
    for (QwtPlot* plot : plots_) {
        plot->enableAxis(QwtPlot::xBottom, plot == plots_.back()); // one time axis, at the bottom
    }
    QwtText time(tr("time (s)"));
    time.setFont(font());
    plots_.back()->setAxisTitle(QwtPlot::xBottom, time);
    export_ = new PlotExport(plots_, this);
    showComCurve(false); // optional, off at first

    connect(&timer_, &QTimer::timeout, this, &LivePlots::refresh);
    setRefreshRate(30.0);
    for (QwtPlot* plot : plots_) {
        plot->setAxisScale(QwtPlot::xBottom, 0.0, window_s_); // until the first samples
    }
    updateUnits();
    replotAll();
}

QWidget* LivePlots::makeControls() {
    // Two rows, so that the plots' column fits a small screen beside the docks (1280x720 with
    // every dock open; one row was 890 px at least).
    auto* bar = new QWidget(this);
    auto* rows = new QVBoxLayout(bar);
    rows->setContentsMargins(4, 2, 4, 2);
    rows->setSpacing(2);
    auto* row = new QHBoxLayout;
    auto* second = new QHBoxLayout;
    rows->addLayout(row);
    rows->addLayout(second);
    pauseButton_ = new QPushButton(tr("Pause"), bar);
    pauseButton_->setObjectName("pauseButton");
    pauseButton_->setCheckable(true);
    pauseButton_->setToolTip(tr("Freeze the plots (the recording goes on); zoom (drag), pan "
                                "(middle button) and the wheel freeze them too"));
    connect(pauseButton_, &QPushButton::toggled, this, &LivePlots::setPaused);
    auto* reset = new QPushButton(tr("Live"), bar);
    reset->setObjectName("liveButton");
    reset->setToolTip(tr("Follow the newest samples again, zooms forgotten"));
    connect(reset, &QPushButton::clicked, this, &LivePlots::resetView);
    windowBox_ = new QComboBox(bar);
    windowBox_->setObjectName("windowBox");
    windowBox_->setToolTip(tr("The time the plots show"));
    for (const auto& [text, seconds] : windowChoices()) {
        windowBox_->addItem(text, seconds);
    }
    windowBox_->setCurrentIndex(windowBox_->findData(window_s_));
    connect(windowBox_, &QComboBox::activated, this,
            [this](int i) { setTimeWindow(windowBox_->itemData(i).toDouble()); });
    normalisedBox_ = new QCheckBox(tr("Paper's units (X_S, 55°, 25°, 10°)"), bar);
    normalisedBox_->setObjectName("normalisedBox");
    normalisedBox_->setToolTip(tr("Normalised as in the paper's figures: X_ZMP by X_S, the "
                                  "lateral, torso and ankle angles by 55°, 25° and 10°"));
    connect(normalisedBox_, &QCheckBox::toggled, this, &LivePlots::setNormalised);
    comBox_ = new QCheckBox(tr("X_CoM reference"), bar);
    comBox_->setObjectName("comReferenceBox");
    connect(comBox_, &QCheckBox::toggled, this, &LivePlots::setComReferenceShown);
    stateLabel_ = new QLabel(bar);
    stateLabel_->setObjectName("plotStateLabel");
    auto* key = new QLabel(bar);
    key->setText(tr("<span style='background:%1'>&nbsp;single support&nbsp;</span> "
                    "<span style='background:%2'>&nbsp;double support&nbsp;</span>")
                     .arg(SupportShading::singleSupportColour().name(QColor::HexArgb),
                          SupportShading::doubleSupportColour().name(QColor::HexArgb)));
    row->addWidget(pauseButton_);
    row->addWidget(reset);
    row->addWidget(new QLabel(tr("Window:"), bar));
    row->addWidget(windowBox_);
    row->addStretch(1);
    row->addWidget(stateLabel_);
    second->addWidget(comBox_);
    second->addWidget(normalisedBox_);
    second->addStretch(1);
    second->addWidget(key);
    return bar;
}

void LivePlots::makePlot(const PlotChannels& channels, bool numberSteps) {
    const std::size_t index = plotData_.size();
    auto* plot = new QwtPlot(this);
    plot->setObjectName(index == 0 ? QStringLiteral("zmpPlot")
                                   : QStringLiteral("anglePlot%1").arg(index));
    plot->setAutoReplot(false);
    // QwtPlot's own MinimumExpanding makes its size hint its minimum: it must shrink to fit
    // 1280x720 (the shell's tst_main_window::fitsTheSmallScreensAndEveryDockIsInView).
    plot->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    plot->setMinimumHeight(60);
    auto* canvas = new QwtPlotCanvas(plot); // raster canvas: works offscreen and everywhere
    canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, true);
    plot->setCanvas(canvas);
    // The left axes line up whatever their labels, so the four canvases share one time axis.
    plot->axisScaleDraw(QwtPlot::yLeft)
        ->setMinimumExtent(fontMetrics().horizontalAdvance(QStringLiteral("-8888.8")) + 10);
    Plot p;
    p.plot = plot;
    p.channels = channels;
    p.grid = new QwtPlotGrid;
    p.grid->attach(plot);
    p.shading = new SupportShading(history_, numberSteps);
    p.shading->attach(plot);
    const auto& styles = nthOrLast(curveStyles(), index);
    for (std::size_t i = 0; i < channels.channels.size(); ++i) {
        auto* curve = new LivePlotsCurve(channels.channels[i].name);
        curve->setPen(QColor(), 1.5, nthOrLast(styles, i)); // coloured by applyColours()
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
        // Thousands of points on a few hundred pixels: let Qwt drop what cannot be seen.
        curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
        curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
        auto* series = new ChannelSeries(history_, channels.channels[i], normalised_);
        curve->setData(series); // the curve owns the series
        curve->attach(plot);
        p.series.push_back(series);
        p.curves.push_back(curve);
    }
    auto* legend = new QwtPlotLegendItem; // inside the canvas: no height taken from the plot
    legend->setAlignmentInCanvas(Qt::AlignTop | Qt::AlignRight);
    legend->setMaxColumns(static_cast<uint>(channels.channels.size()));
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setMargin(2);
    legend->attach(plot);
    p.legend = legend;

    p.cursor = new PlotCursor(plot, channels.unit);
    connect(p.cursor, &PlotCursor::zoomBeginning, this, [this] { setPaused(true); });
    auto* panner = new QwtPlotPanner(plot->canvas());
    panner->setMouseButton(Qt::MiddleButton);
    auto* magnifier = new QwtPlotMagnifier(plot->canvas());
    magnifier->setAxisEnabled(QwtPlot::yLeft, false); // the wheel zooms time, on every plot
    magnifier->setMouseButton(Qt::NoButton);
    magnifier->setWheelFactor(1.1); // wheel forward zooms in, as on a map
    // Qwt tells a scale's change during the replot that made it: follow it afterwards.
    connect(
        plot->axisWidget(QwtPlot::xBottom), &QwtScaleWidget::scaleDivChanged, this,
        [this, plot] { followTime(plot); }, Qt::QueuedConnection);
    plotData_.push_back(std::move(p));
    plots_.push_back(plot);
}

void LivePlots::makeFootEdges(const Normalisation&) {
    QwtPlot* plot = zmpPlot();
    const auto edge = [plot](const QString& label, Qt::Alignment align) {
        auto* m = new QwtPlotMarker(label);
        m->setLineStyle(QwtPlotMarker::HLine);
        m->setLabel(QwtText(label)); // coloured by applyColours()
        m->setLabelAlignment(align);
        m->attach(plot);
        return m;
    };
    toeEdge_ = edge(tr("toe +X_S"), Qt::AlignLeft | Qt::AlignBottom);
    heelEdge_ = edge(tr("heel −X_S"), Qt::AlignLeft | Qt::AlignTop);
}

void LivePlots::applyColours() {
    const PlotColours c = ColorScheme::plotColours(palette());
    for (std::size_t i = 0; i < plotData_.size(); ++i) {
        Plot& p = plotData_[i];
        p.plot->setCanvasBackground(c.canvas);
        p.grid->setMajorPen(c.grid, 0, Qt::DotLine);
        p.shading->setColours(c.stepNumber, c.runBreak);
        const auto& colours = nthOrLast(c.curves, i);
        for (std::size_t k = 0; k < p.curves.size(); ++k) {
            QPen pen = p.curves[k]->pen();
            pen.setColor(nthOrLast(colours, k));
            p.curves[k]->setPen(pen);
        }
        p.legend->setTextPen(c.legendText);
        p.legend->setBackgroundBrush(c.legendBackground);
        p.legend->setBorderPen(QPen(c.legendBorder));
        p.cursor->setColours(c.cursorText, c.cursorBackground);
    }
    for (QwtPlotMarker* m : {toeEdge_, heelEdge_}) {
        m->setLinePen(c.footEdge, 1, Qt::DashDotLine);
        QwtText label = m->label();
        label.setColor(c.footLabel);
        m->setLabel(label);
    }
}

void LivePlots::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange && !plotData_.empty()) {
        applyColours(); // View ▸ Colours: the plots follow the palette
        replotAll();
    }
}

void LivePlots::setNormalised(bool normalised) {
    if (normalisedBox_->isChecked() != normalised) {
        normalisedBox_->setChecked(normalised); // comes back here through toggled()
        return;
    }
    if (normalised == normalised_)
        return;
    normalised_ = normalised;
    updateUnits();
}

void LivePlots::updateUnits() {
    for (Plot& p : plotData_) {
        for (auto* s : p.series) {
            s->setNormalised(normalised_);
        }
        const Channel& first = p.channels.channels.front();
        QString title;
        if (!normalised_) {
            title = tr("%1 (%2)").arg(p.channels.quantity, p.channels.unit);
        } else if (first.unit == QStringLiteral("mm")) {
            title = tr("%1 / X_S").arg(p.channels.quantity);
        } else {
            title = tr("%1 / %2°")
                        .arg(p.channels.quantity)
                        .arg(first.normaliser * kDegPerRad, 0, 'g', 3);
        }
        // One line, in the plots' font: a wrapped title would widen one axis and the canvases
        // would no longer line up on the shared time axis.
        QwtText axisTitle(title);
        QFont titleFont = font();
        titleFont.setBold(false);
        axisTitle.setFont(titleFont);
        axisTitle.setRenderFlags(Qt::AlignHCenter);
        p.plot->setAxisTitle(QwtPlot::yLeft, axisTitle);
        p.cursor->setUnit(normalised_ ? QString() : p.channels.unit);
        p.yRange.reset();
    }
    const double edge = normalised_ ? 1.0 : 1000.0 * sensorX_m_;
    toeEdge_->setYValue(edge);
    heelEdge_->setYValue(-edge);
    if (paused_) {
        for (Plot& p : plotData_) {
            fitY(p);
        }
        replotAll();
    } else {
        shownRevision_ = ~std::uint64_t{0};
        refresh();
    }
}

void LivePlots::setRefreshRate(double hz) {
    hz = std::clamp(hz, 1.0, 60.0); // a display refreshes at 60 Hz: more is wasted work
    timer_.start(static_cast<int>(1000.0 / hz));
}

void LivePlots::setTimeWindow(double seconds) {
    if (!std::isfinite(seconds))
        return;
    window_s_ = std::clamp(seconds, kMinWindow_s, kMaxWindow_s);
    const int item = windowBox_->findData(window_s_);
    if (item >= 0) {
        windowBox_->setCurrentIndex(item);
    }
    if (paused_) {
        // Frozen: the new window ends where the view ends.
        const double end = plots_.front()->axisScaleDiv(QwtPlot::xBottom).upperBound();
        for (QwtPlot* plot : plots_) {
            plot->setAxisScale(QwtPlot::xBottom, end - window_s_, end);
        }
        replotAll();
    } else {
        shownRevision_ = ~std::uint64_t{0};
        refresh();
    }
}

void LivePlots::setComReferenceShown(bool shown) {
    if (comBox_->isChecked() != shown) {
        comBox_->setChecked(shown);
        return;
    }
    showComCurve(shown);
    plotData_.front().yRange.reset();
    fitY(plotData_.front());
    zmpPlot()->replot();
}

void LivePlots::showComCurve(bool shown) {
    const Plot& zmp = plotData_.front();
    for (std::size_t i = 0; i < zmp.curves.size(); ++i) {
        if (zmp.series[i]->channel().id == Channel::Id::XComRef) {
            zmp.curves[i]->setVisible(shown);
            zmp.curves[i]->setItemAttribute(QwtPlotItem::Legend, shown);
        }
    }
}

bool LivePlots::comReferenceShown() const {
    return comBox_->isChecked();
}

QVariantMap LivePlots::choices() const {
    return {{QStringLiteral("window_s"), window_s_},
            {QStringLiteral("normalised"), normalised_},
            {QStringLiteral("com_reference"), comReferenceShown()}};
}

void LivePlots::setChoices(const QVariantMap& choices) {
    bool ok = false;
    const double window = choices.value(QStringLiteral("window_s")).toDouble(&ok);
    if (ok && window >= kMinWindow_s && window <= kMaxWindow_s) {
        setTimeWindow(window);
    }
    if (choices.contains(QStringLiteral("normalised"))) {
        setNormalised(choices.value(QStringLiteral("normalised")).toBool());
    }
    if (choices.contains(QStringLiteral("com_reference"))) {
        setComReferenceShown(choices.value(QStringLiteral("com_reference")).toBool());
    }
}

void LivePlots::setPaused(bool paused) {
    if (pauseButton_->isChecked() != paused) {
        pauseButton_->setChecked(paused); // comes back here through toggled()
        return;
    }
    if (paused == paused_)
        return;
    paused_ = paused;
    stateLabel_->setText(paused ? tr("<b>paused</b> — recording goes on") : tr("live"));
    if (paused) {
        for (Plot& p : plotData_) {
            p.cursor->setZoomBase(false); // "back to the start" is the frozen view
        }
    } else {
        for (Plot& p : plotData_) {
            p.yRange.reset();
        }
        shownRevision_ = ~std::uint64_t{0};
        refresh();
    }
    emit pausedChanged(paused);
}

void LivePlots::resetView() {
    setPaused(false);
}

void LivePlots::fitY(Plot& p) {
    AxisRange range{1e300, -1e300};
    for (std::size_t i = 0; i < p.curves.size(); ++i) {
        if (!p.curves[i]->isVisible())
            continue;
        const QRectF r = p.series[i]->boundingRect();
        if (r.width() < 0 || r.height() < 0)
            continue; // no samples in the window
        range.lo = std::min(range.lo, r.top());
        range.hi = std::max(range.hi, r.bottom());
    }
    const bool zmp = &p == &plotData_.front();
    const double unit = normalised_ ? 1.0 : p.series.front()->scale();
    if (zmp) {
        // The foot's edges are always in view: X_ZMP is read against them.
        const double edge = normalised_ ? 1.0 : 1000.0 * sensorX_m_;
        range.lo = std::min(range.lo, -edge);
        range.hi = std::max(range.hi, edge);
    } else if (range.lo > range.hi) {
        range = {0, 0};
    }
    const double minSpan =
        zmp ? 0.0
            : kMinAngleSpan_deg / kDegPerRad * (normalised_ ? p.series.front()->scale() : unit);
    const AxisRange fitted = fitAxis(p.yRange, range, minSpan);
    double lo = fitted.lo;
    double hi = fitted.hi;
    double step = 0;
    QwtLinearScaleEngine engine;
    engine.autoScale(5, lo, hi, step);
    p.plot->setAxisScaleDiv(QwtPlot::yLeft, engine.divideScale(lo, hi, 5, 4, step));
    p.yRange = AxisRange{lo, hi};
}

void LivePlots::refresh() {
    if (paused_ || !isVisible() || history_.revision() == shownRevision_) {
        return;
    }
    shownRevision_ = history_.revision();
    const double end = history_.empty()
                           ? window_s_
                           : std::max(history_.latestTime(), history_.earliestTime() + window_s_);
    for (Plot& p : plotData_) {
        p.plot->setAxisScale(QwtPlot::xBottom, end - window_s_, end);
        for (auto* s : p.series) {
            s->setTimeWindow(end - window_s_, end);
        }
        fitY(p);
    }
    replotAll();
}

void LivePlots::replotAll() {
    // Qwt takes a scale set by setAxisScale() into axisScaleDiv() only in updateAxes().
    for (QwtPlot* plot : plots_) {
        plot->updateAxes();
    }
    const QwtScaleDiv& shown = plots_.front()->axisScaleDiv(QwtPlot::xBottom);
    shownT0_ = shown.lowerBound();
    shownT1_ = shown.upperBound();
    for (Plot& p : plotData_) {
        for (auto* s : p.series) {
            s->setTimeWindow(shownT0_, shownT1_);
        }
        p.plot->replot();
    }
    ++replots_;
}

void LivePlots::followTime(QwtPlot* source) {
    const QwtScaleDiv x = source->axisScaleDiv(QwtPlot::xBottom);
    if (std::abs(x.lowerBound() - shownT0_) < kEqual_s &&
        std::abs(x.upperBound() - shownT1_) < kEqual_s)
        return; // as this class set it: not the operator
    // A zoom, a pan or the wheel on this plot: the view freezes there, and every plot follows.
    setPaused(true);
    for (QwtPlot* plot : plots_) {
        plot->setAxisScale(QwtPlot::xBottom, x.lowerBound(), x.upperBound());
    }
    replotAll();
}

} // namespace zmp::widgets
