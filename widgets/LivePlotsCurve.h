#pragma once

#include <QLineF>
#include <qwt_plot_curve.h>

#include <vector>

class QwtScaleMap;

namespace zmp::widgets {

class ChannelSeries;

/// One curve of the live plots, over a ChannelSeries, weeded to the pixel columns it is drawn
/// on. Of the samples that fall on one column only its vertical extent (the lowest and the
/// highest) is drawn, and the segment from its last sample to the next column's first: the
/// pixels the pen covers are those it covers drawing every sample, with at most two segments
/// a column instead of the window's thousands of samples (a 60 s window at 100 Hz puts 6
/// samples on each of a 1000-pixel canvas's columns). Segments that continue one another in a
/// straight line are one. They are drawn as separate segments rather than one polyline: for a
/// pen wider than a pixel without antialiasing, Qt's raster engine draws a segment directly
/// where a polyline goes through its general stroker (joins, a path, its fill), which took
/// half of a replot (docs/performance.md, bench_plots). Other data: drawn as Qwt draws it.
class LivePlotsCurve : public QwtPlotCurve {
public:
    using QwtPlotCurve::QwtPlotCurve;

    /// The segments, in pixels, that draw samples [from, to] of `series` on these maps.
    static void weed(const ChannelSeries& series, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                     std::size_t from, std::size_t to, std::vector<QLineF>& segments);

protected:
    void drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                   const QRectF& canvasRect, int from, int to) const override;

private:
    mutable std::vector<QLineF> segments_; ///< kept between draws: a replot allocates nothing
};

} // namespace zmp::widgets
