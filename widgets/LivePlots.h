#pragma once

#include "widgets/AxisFit.h"
#include "widgets/Channel.h"
#include "widgets/SampleHistory.h"

#include <QTimer>
#include <QVariantMap>
#include <QWidget>

#include <optional>
#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotGrid;
class QwtPlotLegendItem;
class QwtPlotMarker;
class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace zmp::widgets {

class ChannelSeries;
class PlotCursor;
class PlotExport;
class SupportShading;

/// The console's live plots, after the paper's Figs. 10-12: X_ZMP with its reference (and,
/// optionally, the CoM's) between the foot's edges ±X_S; θ lateral; θ torso designed and
/// actual; θ ankle designed and actual. Each has its own axis fitted to what it shows, in mm
/// and degrees (or the paper's normalised units), all on one shared time axis, with the
/// walk's single and double support shaded and its steps numbered.
///
/// Live, the window follows the newest sample; paused (the Pause button, or any zoom, pan or
/// wheel on a plot) the view stays while the history goes on filling; Live returns. Replots
/// are coalesced: a timer (default 30 Hz, never above 60) replots only when the history changed.
/// The colours are the palette's (ColorScheme::plotColours, light or dark) and follow it.
class LivePlots : public QWidget {
    Q_OBJECT
public:
    static constexpr double kMinWindow_s = 5.0;
    static constexpr double kMaxWindow_s = 600.0;

    LivePlots(const SampleHistory& history, const Normalisation& normalisation,
              QWidget* parent = nullptr);

    void setNormalised(bool normalised);
    bool normalised() const { return normalised_; }
    void setRefreshRate(double hz);
    /// The time shown, clamped to [5 s, 10 min].
    void setTimeWindow(double seconds);
    double timeWindow() const { return window_s_; }
    void setComReferenceShown(bool shown);
    bool comReferenceShown() const;
    bool paused() const { return paused_; }

    /// The operator's choices (window, units, CoM reference) for QSettings, and back; unknown
    /// or out-of-range values are ignored.
    QVariantMap choices() const;
    void setChoices(const QVariantMap& choices);

    /// How many times the plots were redrawn (tests and benchmarks read it).
    std::uint64_t replots() const { return replots_; }
    /// The plots, top to bottom: X_ZMP, θ lateral, θ torso, θ ankle.
    const std::vector<QwtPlot*>& plots() const { return plots_; }
    QwtPlot* zmpPlot() const { return plots_.front(); }
    /// File ▸ Export plots (PNG or SVG of the plots as shown).
    PlotExport* exporter() const { return export_; }

public slots:
    /// Replots now if the history changed since the last replot (nothing while paused).
    void refresh();
    /// Freezes the view (recording goes on) or follows the newest sample again.
    void setPaused(bool paused);
    /// Back to live, zooms forgotten.
    void resetView();

signals:
    void pausedChanged(bool paused);

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Plot {
        QwtPlot* plot = nullptr;
        PlotCursor* cursor = nullptr;
        QwtPlotGrid* grid = nullptr;
        SupportShading* shading = nullptr;
        QwtPlotLegendItem* legend = nullptr;
        std::vector<ChannelSeries*> series; // owned by their curves
        std::vector<QwtPlotCurve*> curves;
        PlotChannels channels;
        std::optional<AxisRange> yRange;
    };

    QWidget* makeControls();
    void makePlot(const PlotChannels& channels, bool numberSteps);
    void makeFootEdges(const Normalisation& normalisation);
    /// The palette's plot colours (ColorScheme::plotColours) on every canvas, curve, marker,
    /// legend and label.
    void applyColours();
    void updateUnits();
    void showComCurve(bool shown);
    void fitY(Plot& p);
    void alignAxes();
    void replotAll();
    /// A plot's time axis changed: all follow it, and a change the operator made pauses.
    void followTime(QwtPlot* source);

    const SampleHistory& history_;
    double sensorX_m_;
    bool normalised_ = false;
    bool paused_ = false;
    bool applying_ = false; // the plots' scales are being set by this class, not the operator
    double window_s_ = 20.0;
    double shownT0_ = 0; // the time axis as this class last set it on every plot
    double shownT1_ = 0;
    std::vector<Plot> plotData_;
    std::vector<QwtPlot*> plots_;
    QwtPlotMarker* toeEdge_ = nullptr;
    QwtPlotMarker* heelEdge_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QComboBox* windowBox_ = nullptr;
    QCheckBox* normalisedBox_ = nullptr;
    QCheckBox* comBox_ = nullptr;
    QLabel* stateLabel_ = nullptr;
    PlotExport* export_ = nullptr;
    QTimer timer_;
    std::uint64_t shownRevision_ = ~std::uint64_t{0};
    std::uint64_t replots_ = 0;
};

} // namespace zmp::widgets
