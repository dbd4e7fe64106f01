#pragma once

#include "widgets/SampleHistory.h"

#include <QColor>
#include <QRectF>
#include <qwt_plot_item.h>

#include <utility>
#include <vector>

namespace zmp::widgets {

/// The plots' backdrop from the history: single and double support shaded in two colours,
/// each step's number at its start (on the plot that shows them), and a line where a new run
/// began (a reconnect). Drawn from SampleHistory::phases() and runBreaks() within the visible
/// time, behind the curves.
class SupportShading : public QwtPlotItem {
public:
    static constexpr int kRtti = QwtPlotItem::Rtti_PlotUserItem + 13;
    static QColor singleSupportColour();
    static QColor doubleSupportColour();

    SupportShading(const SampleHistory& history, bool numberSteps);

    /// The step numbers' colour and the run breaks' (the palette's: ColorScheme::plotColours).
    void setColours(const QColor& stepNumber, const QColor& runBreak);
    QColor stepNumberColour() const { return stepNumber_; }
    QColor runBreakColour() const { return runBreak_; }

    int rtti() const override { return kRtti; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;

private:
    const SampleHistory& history_;
    bool numberSteps_;
    QColor stepNumber_{60, 60, 60};
    QColor runBreak_{120, 120, 120};
    // What one draw() lays down, kept between draws so that a replot allocates nothing.
    mutable std::vector<QRectF> single_;
    mutable std::vector<QRectF> double_;
    mutable std::vector<std::pair<double, int>> numbers_; ///< x in pixels, the step
};

} // namespace zmp::widgets
