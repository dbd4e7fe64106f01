#include "widgets/SupportShading.h"

#include <QPainter>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <algorithm>

namespace zmp::widgets {

QColor SupportShading::singleSupportColour() {
    return {70, 130, 230, 38};
}
QColor SupportShading::doubleSupportColour() {
    return {240, 160, 40, 60};
}

SupportShading::SupportShading(const SampleHistory& history, bool numberSteps)
    : QwtPlotItem(QwtText(QStringLiteral("support phases")))
    , history_(history)
    , numberSteps_(numberSteps) {
    setZ(-10); // behind the grid and the curves
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setItemAttribute(QwtPlotItem::Legend, false);
}

void SupportShading::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap&,
                          const QRectF& canvasRect) const {
    const double t0 = std::min(xMap.s1(), xMap.s2());
    const double t1 = std::max(xMap.s1(), xMap.s2());
    painter->save();
    painter->setPen(Qt::NoPen);
    int lastNumbered = -1;
    const QFontMetrics metrics(painter->font());
    for (const PhaseSpan& span : history_.phases()) {
        if (span.end_s < t0 || span.begin_s > t1)
            continue;
        const double x0 = std::max(xMap.transform(span.begin_s), canvasRect.left());
        const double x1 = std::min(xMap.transform(span.end_s), canvasRect.right());
        painter->setBrush(span.phase == session::SupportPhase::Single ? singleSupportColour()
                                                                      : doubleSupportColour());
        painter->drawRect(
            QRectF(x0, canvasRect.top(), std::max(x1 - x0, 1.0), canvasRect.height()));
        if (numberSteps_ && span.step != lastNumbered && span.begin_s >= t0) {
            // The step's number where it begins, at the top, clear of the legend at the right.
            painter->setPen(QColor(60, 60, 60));
            painter->drawText(QPointF(x0 + 3, canvasRect.top() + metrics.ascent() + 2),
                              QStringLiteral("%1").arg(span.step));
            painter->setPen(Qt::NoPen);
        }
        lastNumbered = span.step;
    }
    painter->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
    for (double t : history_.runBreaks()) {
        if (t < t0 || t > t1)
            continue;
        const double x = xMap.transform(t);
        painter->drawLine(QPointF(x, canvasRect.top()), QPointF(x, canvasRect.bottom()));
    }
    painter->restore();
}

} // namespace zmp::widgets
