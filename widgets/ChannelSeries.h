#pragma once

#include "widgets/Channel.h"
#include "widgets/SampleHistory.h"

#include <qwt_series_data.h>

#include <cstdint>

namespace zmp::widgets {

/// A Qwt series over one channel of the sample history in a time window, read in place (no
/// copy per replot): x is the history's time in seconds, y the channel in the chosen view. Only
/// the samples of the window (and one on each side) are handed to Qwt, so a replot costs the
/// window's samples, not the whole 10 min history's.
class ChannelSeries : public QwtSeriesData<QPointF> {
public:
    ChannelSeries(const SampleHistory& history, Channel channel, bool normalised);

    void setNormalised(bool normalised);
    /// The time window [t0, t1] shown (the history's time axis).
    void setTimeWindow(double t0, double t1);
    const Channel& channel() const { return channel_; }
    /// SI -> the value plotted.
    double scale() const { return scale_; }

    size_t size() const override;
    QPointF sample(size_t i) const override;
    /// The window's samples' bounds (an invalid rectangle when there are none).
    QRectF boundingRect() const override;

private:
    void update() const;

    const SampleHistory& history_;
    Channel channel_;
    double scale_ = 0;
    double t0_ = 0;
    double t1_ = 0;
    // The window's index range and bounds, for the history's revision they were computed at.
    mutable std::uint64_t rangeRevision_ = ~std::uint64_t{0};
    mutable std::size_t first_ = 0;
    mutable std::size_t count_ = 0;
    mutable std::uint64_t boundsRevision_ = ~std::uint64_t{0};
    mutable QRectF bounds_;
};

} // namespace zmp::widgets
