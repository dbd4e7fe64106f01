#include "widgets/SweepHeatMap.h"

#include "widgets/FigurePlot.h"

#include <QPen>
#include <qwt_color_map.h>
#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_shapeitem.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace zmp::widgets {

namespace {

/// The spacing of an axis's values (a lone value gets a cell 0.05 wide).
double cellSize(const experiment::GridAxis& axis) {
    return axis.count > 1 ? std::abs(axis.to - axis.from) / (axis.count - 1) : 0.05;
}

std::unique_ptr<QwtLinearColorMap> colorMap() {
    // Low XN_RMS (better tracking) blue, high red.
    auto map = std::make_unique<QwtLinearColorMap>(QColor(49, 54, 149), QColor(165, 0, 38));
    map->addColorStop(0.5, QColor(255, 255, 191));
    return map;
}

} // namespace

QwtPlot* makeSweepHeatMap(const experiment::SweepResult& result, QWidget* parent) {
    auto* plot = new QwtPlot(parent);
    plot->setObjectName("sweepHeatMap");
    plot->setCanvasBackground(Qt::white);
    plot->setTitle(QStringLiteral("XN_RMS (eq. 12) by α and H: proposed reference, B %1 m, "
                                  "T_s %2 s, controller %3")
                       .arg(result.spec.stepLength_m)
                       .arg(result.spec.swingTime_s)
                       .arg(QString::fromStdString(result.spec.controller)));
    plot->setAxisTitle(QwtPlot::xBottom, QStringLiteral("α (fraction of the step length)"));
    plot->setAxisTitle(QwtPlot::yLeft, QStringLiteral("H (constant)"));

    double lo = INFINITY, hi = -INFINITY;
    for (const auto& c : result.cells) {
        if (c.state == experiment::CellState::Walked && !c.xn.empty()) {
            const double v = experiment::spreadOf(c.xn).mean;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    if (!std::isfinite(lo)) {
        lo = 0;
        hi = 1;
    }
    if (hi <= lo) {
        hi = lo + 1e-3;
    }
    const QwtInterval range(lo, hi);
    const auto map = colorMap();
    const double da = cellSize(result.spec.alpha), dh = cellSize(result.spec.h);
    for (std::size_t i = 0; i < result.cells.size(); ++i) {
        const auto& c = result.cells[i];
        const bool walked = c.state == experiment::CellState::Walked && !c.xn.empty();
        const double v = walked ? experiment::spreadOf(c.xn).mean : NAN;
        auto* rect = new QwtPlotShapeItem;
        rect->setRect(QRectF(c.alpha - da / 2, c.h - dh / 2, da, dh));
        rect->setBrush(walked ? QColor(map->rgb(range, v)) : QColor(110, 110, 110));
        rect->setPen(QPen(Qt::white, 0));
        rect->attach(plot);
        QString label = walked ? QString::number(v, 'f', 3)
                               : QString::fromUtf8(experiment::cellStateName(c.state));
        const bool best = result.best && *result.best == i;
        if (best) {
            label = QStringLiteral("best\n") + label;
            auto* outline = new QwtPlotShapeItem;
            outline->setRect(QRectF(c.alpha - da / 2, c.h - dh / 2, da, dh));
            outline->setPen(QPen(Qt::black, 3));
            outline->setZ(rect->z() + 1);
            outline->attach(plot);
        }
        if (result.cells.size() <= 400) {
            auto* marker = new QwtPlotMarker;
            marker->setValue(c.alpha, c.h);
            QwtText text(label);
            text.setColor(walked ? Qt::black : Qt::white);
            QFont font = text.font();
            font.setPointSizeF(result.cells.size() > 100 ? 6 : 8);
            font.setBold(best);
            text.setFont(font);
            marker->setLabel(text);
            marker->setLabelAlignment(Qt::AlignCenter);
            marker->setZ(rect->z() + 2);
            marker->attach(plot);
        }
    }
    const auto& a = result.spec.alpha;
    const auto& h = result.spec.h;
    plot->setAxisScale(QwtPlot::xBottom, std::min(a.from, a.to) - da / 2,
                       std::max(a.from, a.to) + da / 2);
    plot->setAxisScale(QwtPlot::yLeft, std::min(h.from, h.to) - dh / 2,
                       std::max(h.from, h.to) + dh / 2);
    // The colour bar: XN_RMS's scale on the right.
    plot->enableAxis(QwtPlot::yRight);
    plot->setAxisTitle(QwtPlot::yRight, QStringLiteral("XN_RMS (fraction of X_S)"));
    QwtScaleWidget* bar = plot->axisWidget(QwtPlot::yRight);
    bar->setColorBarEnabled(true);
    bar->setColorMap(range, colorMap().release()); // the widget owns it
    plot->setAxisScale(QwtPlot::yRight, range.minValue(), range.maxValue());
    plot->replot();
    return plot;
}

bool writeSweepHeatMap(const experiment::SweepResult& result, const QString& base, QString* error) {
    std::unique_ptr<QwtPlot> plot(makeSweepHeatMap(result));
    return writePlotFiles(*plot, base, QSize(1000, 800), error);
}

} // namespace zmp::widgets
