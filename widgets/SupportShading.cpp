#include "widgets/SupportShading.h"

#include <QPainter>
#include <qwt_plot.h>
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

void SupportShading::setColours(const QColor& stepNumber, const QColor& runBreak) {
    stepNumber_ = stepNumber;
    runBreak_ = runBreak;
}

namespace {
/// `over` laid on `under` (source-over): the shading's translucent colour as an opaque one.
QColor blended(const QColor& over, const QColor& under) {
    const double a = over.alphaF();
    const auto mix = [a](double o, double u) {
        return o * a + u * (1.0 - a);
    };
    return QColor::fromRgbF(static_cast<float>(mix(over.redF(), under.redF())),
                            static_cast<float>(mix(over.greenF(), under.greenF())),
                            static_cast<float>(mix(over.blueF(), under.blueF())));
}
} // namespace

void SupportShading::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap&,
                          const QRectF& canvasRect) const {
    const double t0 = std::min(xMap.s1(), xMap.s2());
    const double t1 = std::max(xMap.s1(), xMap.s2());
    painter->save();
    painter->setPen(Qt::NoPen);
    // The shading is the lowest item, laid on the canvas's own background only: drawn in the
    // colours that blending would give, opaque, it looks the same and fills at memory speed
    // (translucent fills are blended span by span, a third of a replot's time: bench_plots).
    single_.clear();
    double_.clear();
    numbers_.clear();
    int lastNumbered = -1;
    for (const PhaseSpan& span : history_.phases()) {
        if (span.end_s < t0 || span.begin_s > t1)
            continue;
        const double x0 = std::max(xMap.transform(span.begin_s), canvasRect.left());
        const double x1 = std::min(xMap.transform(span.end_s), canvasRect.right());
        (span.phase == session::SupportPhase::Single ? single_ : double_)
            .push_back(QRectF(x0, canvasRect.top(), std::max(x1 - x0, 1.0), canvasRect.height()));
        if (numberSteps_ && span.step != lastNumbered && span.begin_s >= t0)
            numbers_.push_back({x0, span.step});
        lastNumbered = span.step;
    }
    const QColor background = plot() ? plot()->canvasBackground().color() : QColor(Qt::white);
    painter->setBrush(blended(singleSupportColour(), background));
    painter->drawRects(single_.data(), static_cast<int>(single_.size()));
    painter->setBrush(blended(doubleSupportColour(), background));
    painter->drawRects(double_.data(), static_cast<int>(double_.size()));
    if (!numbers_.empty()) {
        // Each step's number where it begins, at the top, clear of the legend at the right.
        const QFontMetrics metrics(painter->font());
        painter->setPen(stepNumber_);
        for (const auto& [x, step] : numbers_) {
            painter->drawText(QPointF(x + 3, canvasRect.top() + metrics.ascent() + 2),
                              QString::number(step));
        }
    }
    painter->setPen(QPen(runBreak_, 1, Qt::DashLine));
    for (double t : history_.runBreaks()) {
        if (t < t0 || t > t1)
            continue;
        const double x = xMap.transform(t);
        painter->drawLine(QPointF(x, canvasRect.top()), QPointF(x, canvasRect.bottom()));
    }
    painter->restore();
}

} // namespace zmp::widgets
