#include "widgets/ChannelSeries.h"

#include <algorithm>

namespace zmp::widgets {

ChannelSeries::ChannelSeries(const SampleHistory& history, Channel channel, bool normalised)
    : history_(history)
    , channel_(std::move(channel))
    , scale_(0) {
    setNormalised(normalised);
}

void ChannelSeries::setNormalised(bool normalised) {
    scale_ = normalised ? 1.0 / channel_.normaliser : channel_.physicalScale;
    boundsRevision_ = ~std::uint64_t{0};
}

QPointF ChannelSeries::sample(size_t i) const {
    const auto& s = history_.at(i);
    return {s.robotTime_s, scale_ * channel_.si(s)};
}

QRectF ChannelSeries::boundingRect() const {
    // Qwt asks for the bounds on every replot; recompute only when the history changed.
    if (boundsRevision_ == history_.revision()) {
        return bounds_;
    }
    boundsRevision_ = history_.revision();
    if (history_.empty()) {
        bounds_ = QRectF(1.0, 1.0, -2.0, -2.0); // invalid: Qwt ignores it
        return bounds_;
    }
    double lo = sample(0).y();
    double hi = lo;
    for (size_t i = 1; i < size(); ++i) {
        const double y = sample(i).y();
        lo = std::min(lo, y);
        hi = std::max(hi, y);
    }
    const double t0 = history_.at(0).robotTime_s;
    bounds_ = QRectF(t0, lo, history_.latestTime() - t0, hi - lo);
    return bounds_;
}

} // namespace zmp::widgets
