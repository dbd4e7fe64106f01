#pragma once

#include <QColor>
#include <QString>
#include <qwt_plot_zoomer.h>

class QwtPlot;

namespace zmp::widgets {

/// A plot's mouse: the cursor reads the time and the value of every visible curve at that time
/// (the nearest sample), and a dragged rectangle zooms (right button: back one zoom, Ctrl+right:
/// back to where the zoom began). It announces a zoom before it begins, so that the live plots
/// can freeze first.
class PlotCursor : public QwtPlotZoomer {
    Q_OBJECT
public:
    PlotCursor(QwtPlot* plot, QString unit);

    void setUnit(const QString& unit) { unit_ = unit; }
    /// The readout's and the rubber band's colour, and the readout's background (the
    /// palette's: ColorScheme::plotColours).
    void setColours(const QColor& text, const QColor& background);
    /// What the cursor shows at plot coordinates `pos` (time, value).
    QwtText textAt(const QPointF& pos) const;

signals:
    void zoomBeginning();

protected:
    QwtText trackerTextF(const QPointF& pos) const override;
    void begin() override;

private:
    QString unit_;
    QColor background_{255, 255, 255, 220};
};

} // namespace zmp::widgets
