#include "widgets/PlotCursor.h"

#include <QLocale>
#include <QPen>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace zmp::widgets {

namespace {

/// The sample of `curve` nearest to time t (its x grows with the index); false when it has none.
bool nearestSample(const QwtPlotCurve& curve, double t, QPointF& out) {
    const size_t n = curve.dataSize();
    if (n == 0)
        return false;
    size_t lo = 0;
    size_t hi = n; // the first sample at or after t is in [lo, hi]
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (curve.sample(mid).x() < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo == n)
        lo = n - 1;
    else if (lo > 0 && t - curve.sample(lo - 1).x() < curve.sample(lo).x() - t)
        --lo;
    out = curve.sample(lo);
    return true;
}

} // namespace

PlotCursor::PlotCursor(QwtPlot* plot, QString unit)
    : QwtPlotZoomer(plot->canvas(), false)
    , unit_(std::move(unit)) {
    setTrackerMode(QwtPicker::AlwaysOn);
    setRubberBandPen(QPen(QColor(40, 40, 40), 1, Qt::DashLine));
    setTrackerPen(QPen(QColor(20, 20, 20)));
    // Left drag zooms, right goes back one zoom, Ctrl+right back to the start (as Qwt's
    // examples); the middle button is the panner's.
    setMousePattern(QwtEventPattern::MouseSelect2, Qt::RightButton, Qt::ControlModifier);
    setMousePattern(QwtEventPattern::MouseSelect3, Qt::RightButton);
}

QwtText PlotCursor::textAt(const QPointF& pos) const {
    // Machine-independent decimals (the C locale), the unit of the axis, one line per curve.
    const QLocale c = QLocale::c();
    QString text = QStringLiteral("t %1 s").arg(c.toString(pos.x(), 'f', 2));
    for (const QwtPlotItem* item : plot()->itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const auto* curve = static_cast<const QwtPlotCurve*>(item);
        QPointF p;
        if (!curve->isVisible() || !nearestSample(*curve, pos.x(), p))
            continue;
        text += QStringLiteral("\n%1 %2 %3")
                    .arg(curve->title().text(), c.toString(p.y(), 'f', 2), unit_);
    }
    QwtText t(text);
    t.setBackgroundBrush(background_);
    t.setRenderFlags(Qt::AlignLeft);
    return t;
}

void PlotCursor::setColours(const QColor& text, const QColor& background) {
    setRubberBandPen(QPen(text, 1, Qt::DashLine));
    setTrackerPen(QPen(text));
    background_ = background;
}

QwtText PlotCursor::trackerTextF(const QPointF& pos) const {
    return textAt(pos);
}

void PlotCursor::begin() {
    emit zoomBeginning();
    QwtPlotZoomer::begin();
}

} // namespace zmp::widgets
