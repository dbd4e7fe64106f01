#pragma once

#include "widgets/Channel.h"
#include "widgets/SampleHistory.h"

#include <qwt_series_data.h>

#include <algorithm>
#include <cstdint>
#include <deque>

namespace zmp::widgets {

/// A Qwt series over one channel of the sample history in a time window: x is the history's
/// time in seconds, y the channel in the chosen view. The channel's values are kept beside the
/// history, each worked out once when its sample arrives (the designed angles take the
/// kinematics) and dropped as the history trims, so a replot reads plain numbers. Only the
/// samples of the window (and one on each side) are handed to Qwt, so a replot costs the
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

    /// Calls f(time, value) for the window's samples [from, to] in order (as sample() gives
    /// them, without a virtual call and an index look-up each: a replot goes through all).
    template <typename F> void forEach(std::size_t from, std::size_t to, F&& f) const {
        update();
        if (count_ == 0 || from > to)
            return;
        to = std::min(to, count_ - 1);
        auto t = history_.times().cbegin() + static_cast<std::ptrdiff_t>(first_ + from);
        auto v = values_.cbegin() + static_cast<std::ptrdiff_t>(first_ + from);
        for (std::size_t i = from; i <= to; ++i, ++t, ++v) {
            f(*t, scale_ * *v);
        }
    }

    size_t size() const override;
    QPointF sample(size_t i) const override;
    /// The window's samples' bounds (an invalid rectangle when there are none).
    QRectF boundingRect() const override;

private:
    void update() const;
    /// The cache of values made to cover the history's samples now.
    void follow() const;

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
    // The channel's SI value of each of the history's samples, from the one numbered
    // cachedFirst_ (SampleHistory::firstNumber) on.
    mutable std::deque<double> values_;
    mutable std::uint64_t cachedFirst_ = 0;
};

} // namespace zmp::widgets
