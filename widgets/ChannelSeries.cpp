#include "widgets/ChannelSeries.h"

#include <algorithm>

namespace zmp::widgets {

ChannelSeries::ChannelSeries(const SampleHistory& history, Channel channel, bool normalised)
    : history_(history)
    , channel_(std::move(channel)) {
    setNormalised(normalised);
    setTimeWindow(-1e300, 1e300);
}

void ChannelSeries::setNormalised(bool normalised) {
    scale_ = normalised ? 1.0 / channel_.normaliser : channel_.physicalScale;
    boundsRevision_ = ~std::uint64_t{0};
}

void ChannelSeries::setTimeWindow(double t0, double t1) {
    if (t0 == t0_ && t1 == t1_)
        return;
    t0_ = t0;
    t1_ = t1;
    rangeRevision_ = ~std::uint64_t{0};
    boundsRevision_ = ~std::uint64_t{0};
}

void ChannelSeries::update() const {
    // The history's indices move when it trims its oldest samples: look the window up again
    // whenever it changed (two binary searches).
    if (rangeRevision_ == history_.revision())
        return;
    rangeRevision_ = history_.revision();
    const auto [first, last] = history_.range(t0_, t1_);
    first_ = first;
    count_ = last - first;
}

size_t ChannelSeries::size() const {
    update();
    return count_;
}

QPointF ChannelSeries::sample(size_t i) const {
    update();
    if (history_.empty())
        return {};
    const std::size_t k = std::min(first_ + i, history_.size() - 1);
    return {history_.time(k), scale_ * channel_.si(history_.at(k))};
}

QRectF ChannelSeries::boundingRect() const {
    // Asked for on every fit of the axes: recompute only when the history or window changed.
    if (boundsRevision_ == history_.revision())
        return bounds_;
    boundsRevision_ = history_.revision();
    const size_t n = size();
    if (n == 0) {
        bounds_ = QRectF(1.0, 1.0, -2.0, -2.0); // invalid: Qwt ignores it
        return bounds_;
    }
    double lo = sample(0).y();
    double hi = lo;
    for (size_t i = 1; i < n; ++i) {
        const double y = sample(i).y();
        lo = std::min(lo, y);
        hi = std::max(hi, y);
    }
    const double x0 = sample(0).x();
    bounds_ = QRectF(x0, lo, sample(n - 1).x() - x0, hi - lo);
    return bounds_;
}

} // namespace zmp::widgets
