#include "widgets/LivePlotsCurve.h"

#include "widgets/ChannelSeries.h"

#include <QPainter>
#include <qwt_scale_map.h>

#include <cfloat>
#include <cmath>

namespace zmp::widgets {

namespace {

/// Whole pixels, as Qwt aligns a curve on a raster device without antialiasing.
double pixel(double p) {
    return std::floor(p + 0.5);
}

/// Segments in pixels, each merged into the one before when it continues it in a straight line
/// (the union of two such segments, square-capped, is the one from the first's start to the
/// second's end).
class Segments {
public:
    explicit Segments(std::vector<QLineF>& out)
        : out_(out) {
        out_.clear();
    }
    void add(const QPointF& a, const QPointF& b) {
        if (a == b)
            return;
        if (!out_.empty()) {
            QLineF& last = out_.back();
            const QPointF d1 = last.p2() - last.p1();
            const QPointF d2 = b - a;
            if (last.p2() == a && d1.x() * d2.y() == d1.y() * d2.x() &&
                d1.x() * d2.x() + d1.y() * d2.y() > 0) {
                last.setP2(b);
                return;
            }
        }
        out_.emplace_back(a, b);
    }

private:
    std::vector<QLineF>& out_;
};

} // namespace

void LivePlotsCurve::weed(const ChannelSeries& series, const QwtScaleMap& xMap,
                          const QwtScaleMap& yMap, std::size_t from, std::size_t to,
                          std::vector<QLineF>& segments) {
    Segments out(segments);
    // The column being gathered: its x, its first and last sample's values, its extremes (the
    // y map is monotonic, so the extremes in pixels are the values' extremes mapped).
    bool open = false;
    double column = 0;
    double first = 0, last = 0, lo = 0, hi = 0;
    QPointF previousEnd; // the last sample of the column before, in pixels
    bool hasPrevious = false;
    const auto y = [&yMap](double v) {
        return pixel(yMap.transform(v));
    };
    const auto flush = [&] {
        const QPointF start(column, y(first));
        if (hasPrevious)
            out.add(previousEnd, start);
        out.add(QPointF(column, y(lo)), QPointF(column, y(hi)));
        previousEnd = QPointF(column, y(last));
        hasPrevious = true;
    };
    // Where the column being gathered ends in time, a little early: samples before it are on
    // the column without being mapped; those after are mapped (exactly, as the oracle would).
    const bool increasing = xMap.p2() > xMap.p1() && xMap.s2() > xMap.s1();
    const double margin = increasing ? 1e-6 * (xMap.s2() - xMap.s1()) / (xMap.p2() - xMap.p1()) : 0;
    double surelyBefore = -HUGE_VAL;
    series.forEach(from, to, [&](double t, double v) {
        if (!(std::abs(v) <= DBL_MAX) || !(std::abs(t) <= DBL_MAX))
            return; // not finite: nothing to draw; the curve goes on from the sample before
        if (open && t < surelyBefore) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            last = v;
            return;
        }
        const double x = pixel(xMap.transform(t));
        if (open && x == column) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            last = v;
            return;
        }
        if (open)
            flush();
        open = true;
        column = x;
        first = last = lo = hi = v;
        if (increasing)
            surelyBefore = xMap.invTransform(column + 0.5) - margin;
    });
    if (open)
        flush();
}

void LivePlotsCurve::drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                               const QRectF& canvasRect, int from, int to) const {
    const auto* series = dynamic_cast<const ChannelSeries*>(data());
    if (!series) {
        QwtPlotCurve::drawLines(painter, xMap, yMap, canvasRect, from, to);
        return;
    }
    if (to <= from)
        return;
    weed(*series, xMap, yMap, static_cast<std::size_t>(from), static_cast<std::size_t>(to),
         segments_);
    if (segments_.empty())
        return;
    painter->setPen(pen());
    painter->drawLines(segments_.data(), static_cast<int>(segments_.size()));
}

} // namespace zmp::widgets
