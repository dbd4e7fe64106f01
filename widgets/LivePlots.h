#pragma once

#include "widgets/Channel.h"
#include "widgets/SampleHistory.h"

#include <QTimer>
#include <QWidget>

#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QCheckBox;

namespace zmp::widgets {

class ChannelSeries;

/// The two live plots of the console: X_ZMP against its reference, and the lateral, torso and
/// ankle angles (as in the paper's Figs. 6-9), in the normalised view of the paper or in
/// millimetres and degrees. Replots are coalesced: a timer (default 30 Hz, never above 60)
/// replots only when the history changed, so the plots cost nothing while the data stands still.
class LivePlots : public QWidget {
    Q_OBJECT
public:
    LivePlots(const SampleHistory& history, const Normalisation& normalisation,
              QWidget* parent = nullptr);

    void setNormalised(bool normalised);
    bool normalised() const { return normalised_; }
    void setRefreshRate(double hz);
    /// How many times the plots were redrawn (tests and benchmarks read it).
    std::uint64_t replots() const { return replots_; }
    QwtPlot* zmpPlot() const { return zmpPlot_; }
    QwtPlot* anglePlot() const { return anglePlot_; }

public slots:
    /// Replots now if the history changed since the last replot.
    void refresh();

private:
    QwtPlot* makePlot(const QString& title, const std::vector<Channel>& channels,
                      const std::vector<QColor>& colours);
    void updateAxes();

    const SampleHistory& history_;
    bool normalised_ = true;
    QwtPlot* zmpPlot_ = nullptr;
    QwtPlot* anglePlot_ = nullptr;
    QCheckBox* normalisedBox_ = nullptr;
    std::vector<ChannelSeries*> series_; // owned by their curves
    std::vector<Channel> channels_;
    QTimer timer_;
    std::uint64_t shownRevision_ = ~std::uint64_t{0};
    std::uint64_t replots_ = 0;
};

} // namespace zmp::widgets
