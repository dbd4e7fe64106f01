#pragma once

#include "widgets/Channel.h"
#include "widgets/SampleHistory.h"

#include <qwt_series_data.h>

namespace zmp::widgets {

/// A Qwt series over one channel of the sample history, read in place (no copy per replot):
/// x is the robot's time in seconds, y the channel in the chosen view.
class ChannelSeries : public QwtSeriesData<QPointF> {
public:
    ChannelSeries(const SampleHistory& history, Channel channel, bool normalised);

    void setNormalised(bool normalised);

    size_t size() const override { return history_.size(); }
    QPointF sample(size_t i) const override;
    QRectF boundingRect() const override;

private:
    const SampleHistory& history_;
    Channel channel_;
    double scale_;
    mutable std::uint64_t boundsRevision_ = ~std::uint64_t{0};
    mutable QRectF bounds_;
};

} // namespace zmp::widgets
